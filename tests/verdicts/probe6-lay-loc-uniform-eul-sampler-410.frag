// An explicit location on a sampler uniform with GL_ARB_explicit_uniform_location. GL_ARB_explicit_uniform_location
// mesa: accept
#version 410
#extension GL_ARB_explicit_uniform_location : require
layout(location = 3) uniform sampler2D t;
out vec4 color;
void main() { color = texture(t, vec2(0.5)); }
