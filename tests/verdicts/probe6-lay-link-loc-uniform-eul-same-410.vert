// The same uniform at the same explicit location in both stages. GL_ARB_explicit_uniform_location
// mesa: accept
#version 410
#extension GL_ARB_explicit_uniform_location : require
layout(location = 4) uniform vec4 u;
void main() { gl_Position = u; }
