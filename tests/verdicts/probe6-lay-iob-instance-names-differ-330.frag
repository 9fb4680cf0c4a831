// Instance names of a matched block may differ between stages. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
in V { vec4 a; } fromvs;
out vec4 color;
void main() { color = fromvs.a; }
