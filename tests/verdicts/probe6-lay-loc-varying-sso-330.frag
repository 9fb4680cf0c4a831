// Locations on a vertex output and fragment input with GL_ARB_separate_shader_objects. GL_ARB_separate_shader_objects
// mesa: accept
#version 330
#extension GL_ARB_separate_shader_objects : require
layout(location = 2) in vec4 v;
out vec4 color;
void main() { color = v; }
