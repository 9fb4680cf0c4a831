// A fragment output cannot be a double. GLSL 4.00 §4.3.6 "Outputs"
// mesa: reject: 0:4(1): error: fragment shader output cannot have type double
#version 400
out double colour;
void main() {
    colour = 1.0lf;
}
