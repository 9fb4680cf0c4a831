// A sampler-array parameter indexed with a non-constant int in 3.30. GLSL 3.30 §4.1.7 "Samplers"
// mesa: reject: 0:7(51): error: sampler arrays indexed with non-constant expressions are forbidden in GLSL 1.30 and later
#version 330
out vec4 c;
uniform sampler2D s[2];
uniform int i;
vec4 look(sampler2D t[2], int k) { return texture(t[k], vec2(0.5)); }
void main() {
    c = look(s, i);
}
