// An overload `void main(float)` beside `void main()`: main cannot be overloaded (GLSL §6.1: "The function main ... It is an error to ...")
// mesa: reject: 0:4(6): error: main() must not take any parameters
#version 120
void main(float x) { }
void main() { gl_FragColor = vec4(0.5); }
