// A uniform block in 1.30 with `#extension GL_ARB_uniform_buffer_object : enable`. GL_ARB_uniform_buffer_object
// mesa: accept
#version 130
#extension GL_ARB_uniform_buffer_object : enable
uniform B { vec4 a; };
void main() { gl_FragColor = a; }
