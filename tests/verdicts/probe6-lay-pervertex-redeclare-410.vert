// Redeclaring `out gl_PerVertex { vec4 gl_Position; };` in a 4.10 vertex shader. GLSL 4.10 §7.1
// mesa: accept
#version 410
out gl_PerVertex { vec4 gl_Position; };
void main() { gl_Position = vec4(0.0); }
