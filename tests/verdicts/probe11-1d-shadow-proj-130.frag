// textureProj, textureProjOffset, textureProjLod, textureProjGrad on sampler1DShadow. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform sampler1DShadow s;
in vec4 q;
out vec4 c;
void main() { c = vec4(textureProj(s, q), textureProjOffset(s, q, 2), textureProjLod(s, q, 1.0), textureProjGrad(s, q, 0.1, 0.1)); }
