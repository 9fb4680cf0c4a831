// An output written by the vertex shader that the fragment shader does not declare (allowed).
// mesa: accept
#version 410
out vec4 fragColor;
void main() {
    fragColor = vec4(1.0);
}
