// an array of samplers indexed by a function result in 3.30. GLSL 3.30 §4.1.7
// mesa: reject: 0:9(27): error: sampler arrays indexed with non-constant expressions are forbidden in GLSL 1.30 and later
#version 330
uniform sampler2D s[2];
uniform int k;
in vec2 q;
out vec4 c;
int pick() { return k & 1; }
void main() { c = texture(s[pick()], q); }
