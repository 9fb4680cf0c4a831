// `layout(location = N)` on a uniform needs 4.30 or GL_ARB_explicit_uniform_location: an error in 3.30. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(1): error: uniform explicit location requires GL_ARB_explicit_uniform_location and either GL_ARB_explicit_attrib_location or GLSL 3.30.
#version 330
layout(location = 0) uniform vec4 u;
out vec4 color;
void main() { color = u; }
