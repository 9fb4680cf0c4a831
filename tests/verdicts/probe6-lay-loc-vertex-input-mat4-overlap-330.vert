// A mat4 vertex input at 0 (takes 0..3) and a vec4 input at 2 overlap. GLSL 3.30 §4.3.8.1
// mesa: accept
#version 330
layout(location = 0) in mat4 m;
layout(location = 2) in vec4 p;
void main() { gl_Position = m * p; }
