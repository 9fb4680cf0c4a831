// an array of sampler1DArray indexed at run time with texelFetch and textureSize. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform sampler1DArray s[2];
uniform int k;
out vec4 c;
void main() { ivec2 z = textureSize(s[k], 0); c = texelFetch(s[k], z - 1, 0) + textureGrad(s[k], vec2(0.5), 0.1, 0.1); }
