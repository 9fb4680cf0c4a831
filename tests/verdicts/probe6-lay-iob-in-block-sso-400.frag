// Interface blocks matched with GL_ARB_separate_shader_objects enabled. GL_ARB_separate_shader_objects
// mesa: accept
#version 400
#extension GL_ARB_separate_shader_objects : require
in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
