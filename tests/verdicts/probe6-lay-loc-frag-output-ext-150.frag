// `layout(location = 1)` on a fragment output in 1.50 with GL_ARB_explicit_attrib_location. GL_ARB_explicit_attrib_location
// mesa: accept
#version 150
#extension GL_ARB_explicit_attrib_location : require
layout(location = 1) out vec4 color;
void main() { color = vec4(1.0); }
