// an int argument to overloads taking uint and float in 4.00. GLSL 4.00 §6.1
// mesa: reject: 0:8(24): error: no matching function for call to `f(int)'; candidates are:
#version 400
uniform int i;
out vec4 c;
float f(uint x) { return 1.0; }
float f(float x) { return 2.0; }
void main() { c = vec4(f(i)); }
