// `layout(index = N)` on a vertex output is an error: index is for fragment outputs. GLSL 4.10 §4.3.8.2
// mesa: accept
#version 410
layout(location = 0, index = 1) out vec4 v;
void main() { v = vec4(1.0); gl_Position = vec4(0.0); }
