// A location on the vertex output only, the fragment input matched by name. GLSL 4.10 §4.3.8.1
// mesa: accept
#version 410
in vec4 v;
out vec4 color;
void main() { color = v; }
