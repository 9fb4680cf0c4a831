// A float fragment output (narrower than the render target; allowed).
// mesa: accept
#version 330
out float o;
void main() {
    o = 1.0;
}
