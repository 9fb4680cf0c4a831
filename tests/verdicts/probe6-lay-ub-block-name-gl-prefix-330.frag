// A uniform block named with the reserved `gl_` prefix is an error. GLSL 3.30 §3.7
// mesa: reject: 0:0(0): error: identifier `gl_B' uses reserved `gl_' prefix
#version 330
uniform gl_B { vec4 a; };
out vec4 color;
void main() { color = a; }
