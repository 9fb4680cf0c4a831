// A vec3 fragment output (allowed).
// mesa: accept
#version 330
out vec3 o;
void main() {
    o = vec3(1.0);
}
