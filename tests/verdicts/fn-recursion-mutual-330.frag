// No recursion through other functions either (declared by prototypes). GLSL 3.30 §6.1 "Function Definitions"
// mesa: reject: 0:0(0): error: function `float f(float)' has static recursion
#version 330
out vec4 colour;
float g(float x);
float f(float x) { return g(x); }
float g(float x) { return f(x); }
void main() {
    colour = vec4(f(2.0));
}
