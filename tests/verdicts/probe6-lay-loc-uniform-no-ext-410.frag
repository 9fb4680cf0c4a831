// `layout(location = N)` on a uniform in 4.10 without GL_ARB_explicit_uniform_location is an error. GLSL 4.10 §4.3.8
// mesa: reject: 0:4(1): error: uniform explicit location requires GL_ARB_explicit_uniform_location and either GL_ARB_explicit_attrib_location or GLSL 3.30.
#version 410
layout(location = 2) uniform vec4 u;
out vec4 color;
void main() { color = u; }
