// Varying declared in both, written by VS, never read by FS (allowed).
// mesa: accept
#version 110
varying vec4 v;
void main() {
    gl_FragColor = vec4(1.0);
}
