// A global const initialised from a non-const global variable (GLSL §4.3.2 "Constant Qualifier")
// mesa: reject: 0:6(17): error: initializer of const variable `k' must be a constant expression
#version 400
out vec4 c;
float g = 0.5;
const float k = g;
void main() { c = vec4(k); }
