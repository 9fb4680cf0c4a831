// textureSize of sampler1DArray and sampler1DArrayShadow are ivec2. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform sampler1DArray s;
uniform sampler1DArrayShadow t;
out vec4 c;
void main() { ivec2 a = textureSize(s, 0); ivec2 b = textureSize(t, 1); c = vec4(a, b); }
