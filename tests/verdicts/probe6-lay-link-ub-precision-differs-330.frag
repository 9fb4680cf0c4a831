// A block member `highp` in one stage and `mediump` in the other. GLSL 3.30 §4.5.2
// mesa: accept
#version 330
uniform B { mediump vec4 a; };
out vec4 color;
void main() { color = a; }
