// An output written by the vertex shader that the fragment shader does not declare (allowed).
// mesa: accept
#version 130
void main() {
    gl_FragColor = vec4(1.0);
}
