// A fragment output cannot be a bool. GLSL 3.30 §4.3.6 "Outputs"
// mesa: reject: 0:4(1): error: fragment shader output cannot have type bool
#version 330
out bool colour;
void main() {
    colour = true;
}
