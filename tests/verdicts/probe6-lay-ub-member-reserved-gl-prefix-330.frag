// A block member named with the reserved `gl_` prefix is an error. GLSL 3.30 §3.7
// mesa: reject: 0:4(18): error: identifier `gl_thing' uses reserved `gl_' prefix
#version 330
uniform B { vec4 gl_thing; };
out vec4 color;
void main() { color = gl_thing; }
