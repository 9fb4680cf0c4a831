// A fragment output written and then read back (allowed).
// mesa: accept
#version 330
out vec4 o;
void main() {
    o = vec4(0.5);
    o = o * 2.0;
}
