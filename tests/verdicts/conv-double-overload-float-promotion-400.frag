// g(float, double) and g(double, float) called with (float, float): each converts one argument
// float -> double, neither is better, the call is ambiguous. GLSL 4.00 §6.1 "Function Definitions"
// mesa: reject: 0:9(16): error: no matching function for call to `g(float, float)'; candidates are:
#version 400
out vec4 colour;
float g(float a, double b) { return 1.0; }
float g(double a, float b) { return 2.0; }
void main() {
    colour = vec4(g(1.0, 2.0));
}
