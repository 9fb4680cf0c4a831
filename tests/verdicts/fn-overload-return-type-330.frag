// Functions cannot be overloaded by their return type alone. GLSL 3.30 §6.1 "Function Definitions"
// mesa: reject: 0:6(5): error: function `f' return type doesn't match prototype
#version 330
out vec4 colour;
float f(float x) { return x; }
int f(float x) { return 1; }
void main() {
    colour = vec4(f(2.0));
}
