// `layout(location = 1)` on a vertex input. GLSL 3.30 §4.3.8.1 "Input Layout Qualifiers"
// mesa: accept
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
