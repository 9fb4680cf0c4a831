// an array of samplers indexed by a constant expression in 3.30. GLSL 3.30 §4.1.7
// mesa: accept
#version 330
const int N = 3;
uniform sampler2D s[N];
in vec2 q;
out vec4 c;
void main() { c = texture(s[N - 1], q) + texture(s[int(sqrt(4.0)) - 1], q); }
