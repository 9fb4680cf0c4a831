// The gl_PerVertex block arrives in 1.50: redeclaring it in 1.40 is an error. GLSL 1.40 §7.1
// mesa: reject: 0:4(1): error: #version 150 required for using interface blocks
#version 140
out gl_PerVertex { vec4 gl_Position; };
void main() { gl_Position = vec4(0.0); }
