// A fragment output cannot be a matrix. GLSL 3.30 §4.3.6 "Outputs"
// mesa: reject: 0:4(1): error: fragment shader output cannot have struct or matrix type
#version 330
out mat2 colour;
void main() {
    colour = mat2(1.0);
}
