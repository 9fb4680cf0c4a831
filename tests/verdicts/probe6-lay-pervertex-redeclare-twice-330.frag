// Redeclaring gl_PerVertex twice is an error. GLSL 3.30 §7.1
// mesa: reject: 0:0(0): error: interface block `gl_PerVertex' with type `out' already taken in the current scope
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
