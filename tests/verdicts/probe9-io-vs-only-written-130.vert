// An output written by the vertex shader that the fragment shader does not declare (allowed).
// mesa: accept
#version 130
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
