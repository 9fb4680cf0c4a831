// `layout(location = 1)` on a vertex input. GLSL 3.30 §4.3.8.1 "Input Layout Qualifiers"
// mesa: accept
#version 330
layout(location = 1) in vec4 p;
void main() { gl_Position = p; }
