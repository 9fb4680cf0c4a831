// Two vertex inputs at the same location (aliasing). GLSL 3.30 §4.3.8.1
// mesa: accept
#version 330
layout(location = 0) in vec4 a;
layout(location = 0) in vec4 b;
void main() { gl_Position = a + b; }
