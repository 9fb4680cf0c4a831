// A sampler array in a vertex shader indexed with a uniform before 4.00. GLSL 3.30 §4.1.7 "Samplers"
// mesa: reject: 0:7(24): error: sampler arrays indexed with non-constant expressions are forbidden in GLSL 1.30 and later
#version 330
uniform sampler2D s[2];
uniform int i;
void main() {
    gl_Position = texture(s[i], vec2(0.5));
}
