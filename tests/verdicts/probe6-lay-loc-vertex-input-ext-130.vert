// `layout(location = N)` on a vertex input in 1.30 with GL_ARB_explicit_attrib_location. GL_ARB_explicit_attrib_location
// mesa: accept
#version 130
#extension GL_ARB_explicit_attrib_location : require
layout(location = 0) in vec4 p;
void main() { gl_Position = p; }
