// `layout(location = N)` on a vertex output in 4.00 without GL_ARB_separate_shader_objects is an error. GLSL 4.00 §4.3.8
// mesa: reject: 0:4(1): error: shader output explicit location requires GL_ARB_separate_shader_objects extension or GLSL 4.20
#version 400
in vec4 v;
out vec4 color;
void main() { color = v; }
