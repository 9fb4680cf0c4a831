// A negative uniform location is an error. GL_ARB_explicit_uniform_location
// mesa: reject: 0:5(8): error: compile-time constant expressions require GLSL 4.40 or ARB_enhanced_layouts
#version 330
#extension GL_ARB_explicit_uniform_location : require
layout(location = -2) uniform vec4 u;
out vec4 color;
void main() { color = u; }
