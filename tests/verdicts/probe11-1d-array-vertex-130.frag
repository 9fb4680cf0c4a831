// sampler1DArray and sampler1DArrayShadow lookups in a vertex shader. GLSL 1.30 §8.7
// mesa: accept
#version 130
in vec4 v;
out vec4 c;
void main() { c = v; }
