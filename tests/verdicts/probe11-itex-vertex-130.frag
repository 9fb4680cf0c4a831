// filtered lookups on isampler2D and usampler2DArray in a vertex shader. GLSL 1.30 §8.7
// mesa: accept
#version 130
flat in ivec4 v;
out vec4 c;
void main() { c = vec4(v); }
