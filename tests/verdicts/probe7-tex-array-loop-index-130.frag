// A loop index is not a constant expression, so it cannot index a sampler array in 1.30. GLSL 1.30 §4.1.7 "Samplers"
// mesa: reject: 0:8(15): error: sampler arrays indexed with non-constant expressions are forbidden in GLSL 1.30 and later
#version 130
uniform sampler2D s[2];
void main() {
    vec4 a = vec4(0.0);
    for (int i = 0; i < 2; i++)
        a += texture(s[i], vec2(0.5));
    gl_FragColor = a;
}
