// textureSize of samplerCubeArrayShadow and usamplerCubeArray. GLSL 4.00 §8.9
// mesa: accept
#version 400
uniform samplerCubeArrayShadow s;
uniform usamplerCubeArray u;
uniform int lod;
out vec4 c;
void main() { ivec3 a = textureSize(s, lod); ivec3 b = textureSize(u, 1); c = vec4(a + b, 1.0); }
