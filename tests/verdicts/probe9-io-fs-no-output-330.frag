// A fragment shader that writes no output (allowed).
// mesa: accept
#version 330
void main() {
    float x = 1.0;
}
