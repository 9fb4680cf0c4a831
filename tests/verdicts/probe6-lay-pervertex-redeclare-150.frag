// Redeclaring `out gl_PerVertex { vec4 gl_Position; };` in a 1.50 vertex shader. GLSL 1.50 §7.1
// mesa: accept
#version 150

out vec4 color;
void main() { color = vec4(1.0); }
