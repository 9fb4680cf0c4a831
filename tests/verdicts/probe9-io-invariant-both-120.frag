// `invariant` on both sides (GLSL §4.6.1).
// mesa: accept
#version 120
invariant varying vec4 v;
void main() {
    gl_FragColor = v;
}
