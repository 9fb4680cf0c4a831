// An output written by the vertex shader that the fragment shader does not declare (allowed).
// mesa: accept
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
