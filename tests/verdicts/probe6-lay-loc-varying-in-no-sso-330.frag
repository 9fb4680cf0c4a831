// `layout(location = N)` on a fragment input in 3.30 is an error. GLSL 3.30 §4.3.8.1
// mesa: reject: 0:4(1): error: shader input explicit location requires GL_ARB_separate_shader_objects extension or GLSL 4.20
#version 330
layout(location = 0) in vec4 v;
out vec4 color;
void main() { color = v; }
