// A mat2 fragment output (error).
// mesa: reject: 0:4(1): error: fragment shader output cannot have struct or matrix type
#version 150
out mat2 o;
void main() {
    o = mat2(1.0);
}
