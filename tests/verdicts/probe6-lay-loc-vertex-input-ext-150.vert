// `layout(location = N)` on a vertex input in 1.50 with GL_ARB_explicit_attrib_location. GL_ARB_explicit_attrib_location
// mesa: accept
#version 150
#extension GL_ARB_explicit_attrib_location : require
layout(location = 3) in vec4 p;
void main() { gl_Position = p; }
