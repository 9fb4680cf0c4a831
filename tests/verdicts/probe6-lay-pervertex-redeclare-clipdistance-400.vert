// Redeclaring gl_PerVertex with a sized gl_ClipDistance. GLSL 4.00 §7.1
// mesa: accept
#version 400
out gl_PerVertex { vec4 gl_Position; float gl_ClipDistance[2]; };
void main() { gl_Position = vec4(0.0); gl_ClipDistance[0] = 1.0; gl_ClipDistance[1] = 1.0; }
