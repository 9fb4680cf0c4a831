// an array of samplers indexed by a loop counter in 1.30. GLSL 1.30 §4.1.7
// mesa: reject: 0:7(76): error: sampler arrays indexed with non-constant expressions are forbidden in GLSL 1.30 and later
#version 130
uniform sampler2D s[3];
in vec2 q;
out vec4 c;
void main() { vec4 a = vec4(0.0); for (int i = 0; i < 3; i++) a += texture(s[i], q); c = a; }
