// A `return` inside a case of a switch in a helper function (GLSL 3.30 §6.2, §6.4)
// mesa: accept
#version 330
out vec4 c;
uniform int u;
float f(int k) { switch (k) { case 0: return 0.5; default: return 0.25; } }
void main() { c = vec4(f(u)); }
