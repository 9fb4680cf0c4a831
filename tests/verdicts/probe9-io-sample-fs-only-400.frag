// `sample in` in the fragment shader, no auxiliary qualifier in the vertex shader (GLSL 4.00 §4.3.9: auxiliary storage need not match? Mesa).
// mesa: reject: error: vertex shader output `v' lacks sample qualifier, but fragment shader input has sample qualifier
#version 400
sample in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
