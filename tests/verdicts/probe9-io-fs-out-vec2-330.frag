// A vec2 fragment output (allowed).
// mesa: accept
#version 330
out vec2 o;
void main() {
    o = vec2(1.0);
}
