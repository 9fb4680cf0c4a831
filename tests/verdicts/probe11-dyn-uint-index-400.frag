// an array of samplers indexed by a uint. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform sampler2D s[2];
uniform uint u;
in vec2 q;
out vec4 c;
void main() { c = texture(s[u], q) + texture(s[u + 1u & 1u], q); }
