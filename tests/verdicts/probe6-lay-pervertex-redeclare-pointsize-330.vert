// Redeclaring gl_PerVertex with gl_Position and gl_PointSize. GLSL 3.30 §7.1
// mesa: accept
#version 330
out gl_PerVertex { vec4 gl_Position; float gl_PointSize; };
void main() { gl_Position = vec4(0.0); gl_PointSize = 1.0; }
