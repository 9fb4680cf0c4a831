// Interface blocks matched with GL_ARB_separate_shader_objects enabled. GL_ARB_separate_shader_objects
// mesa: accept
#version 400
#extension GL_ARB_separate_shader_objects : require
out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
