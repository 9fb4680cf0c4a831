// Locations on varyings in 4.00 with GL_ARB_separate_shader_objects, matched by location under different names. GL_ARB_separate_shader_objects
// mesa: accept
#version 400
#extension GL_ARB_separate_shader_objects : require
layout(location = 0) out vec4 a;
void main() { a = vec4(1.0); gl_Position = vec4(0.0); }
