// `layout(index = N)` on a vertex output is an error: index is for fragment outputs. GLSL 4.10 §4.3.8.2
// mesa: accept
#version 410

out vec4 color;
void main() { color = vec4(1.0); }
