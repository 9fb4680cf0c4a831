// Redeclaring gl_PerVertex with GL_ARB_separate_shader_objects in 3.30. GL_ARB_separate_shader_objects
// mesa: accept
#version 330
#extension GL_ARB_separate_shader_objects : require
out gl_PerVertex { vec4 gl_Position; };
void main() { gl_Position = vec4(0.0); }
