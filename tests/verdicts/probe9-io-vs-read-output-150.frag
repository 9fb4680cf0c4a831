// The vertex shader reads its own output after writing it (allowed).
// mesa: accept
#version 150
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
