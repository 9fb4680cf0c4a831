// Redeclaring gl_PerVertex with gl_Position and gl_PointSize. GLSL 3.30 §7.1
// mesa: accept
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
