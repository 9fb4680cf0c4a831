// Redeclaring gl_PerVertex with a sized gl_ClipDistance. GLSL 4.00 §7.1
// mesa: accept
#version 400

out vec4 color;
void main() { color = vec4(1.0); }
