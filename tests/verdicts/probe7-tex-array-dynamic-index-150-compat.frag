// Sampler arrays can only be indexed with constant expressions before 4.00, also in compatibility profiles. GLSL 1.50 §4.1.7 "Samplers"
// mesa: reject: 0:7(25): error: sampler arrays indexed with non-constant expressions are forbidden in GLSL 1.30 and later
#version 150 compatibility
uniform sampler2D s[2];
uniform int i;
void main() {
    gl_FragColor = texture(s[i], vec2(0.5));
}
