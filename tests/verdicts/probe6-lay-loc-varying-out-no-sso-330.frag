// `layout(location = N)` on a vertex output needs 4.10 or GL_ARB_separate_shader_objects: an error in 3.30. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(1): error: shader output explicit location requires GL_ARB_separate_shader_objects extension or GLSL 4.20
#version 330
in vec4 v;
out vec4 color;
void main() { color = v; }
