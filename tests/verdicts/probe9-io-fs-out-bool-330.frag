// A bool fragment output (error).
// mesa: reject: 0:4(1): error: fragment shader output cannot have type bool
#version 330
out bool o;
void main() {
    o = true;
}
