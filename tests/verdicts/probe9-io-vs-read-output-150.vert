// The vertex shader reads its own output after writing it (allowed).
// mesa: accept
#version 150
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
    gl_Position = v;
}
