// Two vertex inputs at the same location (aliasing). GLSL 3.30 §4.3.8.1
// mesa: accept
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
