// an array of sampler2DRect indexed by a uniform in 1.40. GLSL 1.40 §4.1.7
// mesa: reject: 0:7(27): error: sampler arrays indexed with non-constant expressions are forbidden in GLSL 1.30 and later
#version 140
uniform sampler2DRect s[2];
uniform int i;
out vec4 c;
void main() { c = texture(s[i], vec2(2.0)); }
