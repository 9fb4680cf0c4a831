// Two definitions of main: an error (GLSL §6.1: a function can only be defined once)
// mesa: reject: 0:6(6): error: function `main' redefined
#version 150
out vec4 c;
void main() { c = vec4(0.5); }
void main() { c = vec4(0.25); }
