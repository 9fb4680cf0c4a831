// Instance names of a matched block may differ between stages. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
out V { vec4 a; } tofs;
void main() { tofs.a = vec4(1.0); gl_Position = vec4(0.0); }
