// a rectangle lookup in a vertex shader (level 0). GLSL 1.40 §8.7
// mesa: accept
#version 140
in vec4 v;
out vec4 c;
void main() { c = v; }
