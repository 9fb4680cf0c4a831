// `layout(location = 0)` on a uniform with GL_ARB_explicit_uniform_location. GL_ARB_explicit_uniform_location
// mesa: accept
#version 330
#extension GL_ARB_explicit_uniform_location : require
layout(location = 0) uniform vec4 u;
out vec4 color;
void main() { color = u; }
