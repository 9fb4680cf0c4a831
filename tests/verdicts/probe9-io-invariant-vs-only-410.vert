// `invariant` on the vertex output only (GLSL ≤4.20 §4.6.1: must match; Mesa?).
// mesa: reject: error: vertex shader output `v' has invariant qualifier, but fragment shader input lacks invariant qualifier
#version 410
invariant out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
