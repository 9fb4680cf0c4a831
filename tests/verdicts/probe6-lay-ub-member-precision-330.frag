// A precision qualifier on a uniform block member. GLSL 3.30 §4.5.2 (no effect on desktop)
// mesa: accept
#version 330
uniform B { highp vec4 a; };
out vec4 color;
void main() { color = a; }
