// A function with the same parameters defined twice. GLSL 3.30 §6.1 "Function Definitions"
// mesa: reject: 0:6(7): error: function `f' redefined
#version 330
out vec4 colour;
float f(float x) { return x; }
float f(float x) { return 2.0 * x; }
void main() {
    colour = vec4(f(2.0));
}
