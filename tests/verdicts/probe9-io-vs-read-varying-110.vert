// The vertex shader reads its own varying after writing it (GLSL 1.10 §4.3.6: allowed).
// mesa: accept
#version 110
varying vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
    gl_Position = v;
}
