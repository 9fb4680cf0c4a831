// `layout(location = N)` on an input block with GL_ARB_separate_shader_objects. GL_ARB_separate_shader_objects
// mesa: accept
#version 330
#extension GL_ARB_separate_shader_objects : require
layout(location = 0) out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
