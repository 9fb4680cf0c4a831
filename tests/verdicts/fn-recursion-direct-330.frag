// No recursion, not even static: a function calling itself. GLSL 3.30 §6.1 "Function Definitions"
// mesa: reject: 0:0(0): error: function `float f(float)' has static recursion
#version 330
out vec4 colour;
float f(float x) { return x > 0.0 ? f(x - 1.0) : 0.0; }
void main() {
    colour = vec4(f(2.0));
}
