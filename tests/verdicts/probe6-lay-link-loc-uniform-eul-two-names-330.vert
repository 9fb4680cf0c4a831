// Two different uniforms at the same explicit location in the two stages. GL_ARB_explicit_uniform_location
// mesa: reject: error: location qualifier for uniform b overlaps previously used location
#version 330
#extension GL_ARB_explicit_uniform_location : require
layout(location = 1) uniform vec4 a;
void main() { gl_Position = a; }
