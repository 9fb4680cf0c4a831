// Sampler arrays "can only be indexed with integral constant expressions" before 4.00. GLSL 330 §4.1.7 "Samplers"
// mesa: reject: 0:8(14): error: sampler arrays indexed with non-constant expressions are forbidden in GLSL 1.30 and later
#version 330
out vec4 c;
uniform sampler2D s[2];
uniform int i;
void main() {
    c = texture(s[i], vec2(0.5));
}
