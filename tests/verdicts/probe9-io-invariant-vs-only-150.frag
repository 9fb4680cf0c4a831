// `invariant` on the vertex output only (GLSL ≤4.20 §4.6.1: must match; Mesa?).
// mesa: reject: error: vertex shader output `v' has invariant qualifier, but fragment shader input lacks invariant qualifier
#version 150
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
