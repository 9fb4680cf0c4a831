// texelFetchOffset on an isampler2D array element chosen at run time. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform isampler2D s[2];
uniform int k;
out vec4 c;
void main() { c = vec4(texelFetchOffset(s[k], ivec2(1), 0, ivec2(-1, 2))); }
