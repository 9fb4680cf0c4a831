// The same uniform at location 4 in one stage and 5 in the other is a link error. GL_ARB_explicit_uniform_location
// mesa: reject: error: explicit locations for uniform `u' have differing values
#version 410
#extension GL_ARB_explicit_uniform_location : require
layout(location = 4) uniform vec4 u;
void main() { gl_Position = u; }
