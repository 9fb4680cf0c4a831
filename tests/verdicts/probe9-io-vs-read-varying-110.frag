// The vertex shader reads its own varying after writing it (GLSL 1.10 §4.3.6: allowed).
// mesa: accept
#version 110
varying vec4 v;
void main() {
    gl_FragColor = v;
}
