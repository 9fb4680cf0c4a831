// an array of samplers indexed by a uniform in a 1.50 vertex shader. GLSL 1.50 §4.1.7
// mesa: reject: 0:8(30): error: sampler arrays indexed with non-constant expressions are forbidden in GLSL 1.30 and later
#version 150
uniform sampler2D s[2];
uniform int k;
in vec4 a;
out vec4 v;
void main() { v = textureLod(s[k], a.xy, 0.0); gl_Position = a; }
