// Locations on a vertex output and fragment input with GL_ARB_separate_shader_objects. GL_ARB_separate_shader_objects
// mesa: accept
#version 330
#extension GL_ARB_separate_shader_objects : require
layout(location = 2) out vec4 v;
void main() { v = vec4(1.0); gl_Position = vec4(0.0); }
