// A block name in one stage equal to a loose uniform's name in the other. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
uniform vec4 B;
out vec4 color;
void main() { color = B; }
