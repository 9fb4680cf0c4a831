// textureLod and textureLodOffset on usampler2DArray. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform usampler2DArray s;
in vec3 q;
out vec4 c;
void main() { uvec4 a = textureLod(s, q, 0.0) + textureLodOffset(s, q, 1.0, ivec2(-1)) + texture(s, q); c = vec4(a); }
