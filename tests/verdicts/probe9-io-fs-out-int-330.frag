// A scalar int fragment output (allowed).
// mesa: accept
#version 330
out int o;
void main() {
    o = 1;
}
