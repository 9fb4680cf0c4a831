// textureProj with vec3 and vec4 on isampler2D. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform isampler2D s;
in vec4 q;
out vec4 c;
void main() { c = vec4(textureProj(s, q.xyz) + textureProj(s, q) + textureProjOffset(s, q, ivec2(2))); }
