// `void main(float x)`: main takes no parameters (GLSL §6.1: main has no parameters and returns void)
// mesa: reject: 0:5(6): error: main() must not take any parameters
#version 400
out vec4 c;
void main(float x) { c = vec4(x); }
