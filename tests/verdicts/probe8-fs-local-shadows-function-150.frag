// A local variable that hides a global function of the same name, then used as a variable (GLSL §4.2 "Scoping": a nested scope hides the outer declaration)
// mesa: accept
#version 150
out vec4 c;
float f(float x) { return x; }
void main() { float f = 0.5; c = vec4(f); }
