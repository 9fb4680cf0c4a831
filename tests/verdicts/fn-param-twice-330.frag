// Two parameters of one name. GLSL 3.30 §6.1 "Function Definitions"
// mesa: reject: 0:5(1): error: parameter `x' redeclared
#version 330
out vec4 colour;
float f(float x, float x) { return x; }
void main() {
    colour = vec4(f(1.0, 2.0));
}
