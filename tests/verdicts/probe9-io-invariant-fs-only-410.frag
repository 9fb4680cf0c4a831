// `invariant` on the fragment input only (GLSL §4.6.1: must match before 4.20).
// mesa: reject: error: vertex shader output `v' lacks invariant qualifier, but fragment shader input has invariant qualifier
#version 410
invariant in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
