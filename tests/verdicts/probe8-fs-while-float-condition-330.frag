// A float as a `while` condition: the condition must be a bool (GLSL §6.3 "Iteration")
// mesa: reject: 0:5(37): error: loop condition must be scalar boolean
#version 330
out vec4 c;
void main() { float s = 1.0; while (s) { s -= 0.5; } c = vec4(s); }
