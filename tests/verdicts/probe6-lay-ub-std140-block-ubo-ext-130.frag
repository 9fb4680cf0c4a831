// A `layout(std140)` uniform block in 1.30 with GL_ARB_uniform_buffer_object. GL_ARB_uniform_buffer_object
// mesa: accept
#version 130
#extension GL_ARB_uniform_buffer_object : require
layout(std140) uniform B { vec4 a; };
void main() { gl_FragColor = a; }
