// textureProjGradOffset and textureProjLodOffset on sampler1DShadow. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform sampler1DShadow s;
in vec4 q;
out vec4 c;
void main() { c = vec4(textureProjGradOffset(s, q, 0.1, 0.1, -4) + textureProjLodOffset(s, q, 0.0, 5)); }
