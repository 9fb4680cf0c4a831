// A uniform location past GL_MAX_UNIFORM_LOCATIONS is an error. GL_ARB_explicit_uniform_location
// mesa: reject: 0:5(1): error: location(s) consumed by uniform u >= MAX_UNIFORM_LOCATIONS (81920)
#version 330
#extension GL_ARB_explicit_uniform_location : require
layout(location = 100000) uniform vec4 u;
out vec4 color;
void main() { color = u; }
