// `invariant` on the vertex output only (GLSL ≤4.20 §4.6.1: must match; Mesa?).
// mesa: reject: error: vertex shader output `v' has invariant qualifier, but fragment shader input lacks invariant qualifier
#version 120
varying vec4 v;
void main() {
    gl_FragColor = v;
}
