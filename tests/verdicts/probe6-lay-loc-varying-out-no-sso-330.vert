// `layout(location = N)` on a vertex output needs 4.10 or GL_ARB_separate_shader_objects: an error in 3.30. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(1): error: shader output explicit location requires GL_ARB_separate_shader_objects extension or GLSL 4.20
#version 330
layout(location = 0) out vec4 v;
void main() { v = vec4(1.0); gl_Position = vec4(0.0); }
