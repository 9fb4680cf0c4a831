// a uint switch with int case labels. GLSL 4.00 §6.2
// mesa: accept
#version 400
uniform uint u;
out vec4 c;
void main() { float r = 0.0; switch (u) { case 1: r = 1.0; break; case 2u: r = 2.0; break; default: break; } c = vec4(r); }
