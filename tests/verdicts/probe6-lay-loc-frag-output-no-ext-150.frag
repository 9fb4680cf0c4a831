// `layout(location = N)` on a fragment output in 1.50 without the extension is an error. GLSL 1.50 §4.3.8
// mesa: reject: 0:4(1): error: shader output explicit location requires GL_ARB_explicit_attrib_location extension or GLSL 3.30
#version 150
layout(location = 0) out vec4 color;
void main() { color = vec4(1.0); }
