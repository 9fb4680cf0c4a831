// Redeclaring gl_PerVertex twice is an error. GLSL 3.30 §7.1
// mesa: reject: 0:0(0): error: interface block `gl_PerVertex' with type `out' already taken in the current scope
#version 330
out gl_PerVertex { vec4 gl_Position; };
out gl_PerVertex { vec4 gl_Position; };
void main() { gl_Position = vec4(0.0); }
