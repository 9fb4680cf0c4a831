// `layout(location = N)` on a fragment output in 1.30 with GL_ARB_explicit_attrib_location. GL_ARB_explicit_attrib_location
// mesa: accept
#version 130
#extension GL_ARB_explicit_attrib_location : require
layout(location = 0) out vec4 color;
void main() { color = vec4(1.0); }
