// A uniform array at 0..1 and a uniform at 1 overlap. GL_ARB_explicit_uniform_location
// mesa: reject: error: location qualifier for uniform b overlaps previously used location
#version 400
#extension GL_ARB_explicit_uniform_location : require
layout(location = 0) uniform float a[2];
layout(location = 1) uniform float b;
out vec4 color;
void main() { color = vec4(a[0] + a[1] + b); }
