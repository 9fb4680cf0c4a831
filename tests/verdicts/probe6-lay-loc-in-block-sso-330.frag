// `layout(location = N)` on an input block with GL_ARB_separate_shader_objects. GL_ARB_separate_shader_objects
// mesa: accept
#version 330
#extension GL_ARB_separate_shader_objects : require
layout(location = 0) in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
