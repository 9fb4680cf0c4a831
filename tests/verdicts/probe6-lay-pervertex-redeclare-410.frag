// Redeclaring `out gl_PerVertex { vec4 gl_Position; };` in a 4.10 vertex shader. GLSL 4.10 §7.1
// mesa: accept
#version 410

out vec4 color;
void main() { color = vec4(1.0); }
