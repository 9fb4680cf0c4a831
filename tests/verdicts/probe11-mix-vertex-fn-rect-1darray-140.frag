// functions taking sampler2DRect and isampler1DArray called in a vertex shader. GLSL 1.40 §6.1
// mesa: accept
#version 140
in vec4 v;
out vec4 c;
void main() { c = v; }
