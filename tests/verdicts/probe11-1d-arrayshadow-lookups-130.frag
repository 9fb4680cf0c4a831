// texture, textureOffset, textureLod, textureGrad on sampler1DArrayShadow. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform sampler1DArrayShadow s;
in vec3 q;
out vec4 c;
void main() { c = vec4(texture(s, q), textureOffset(s, q, -1), textureLod(s, q, 0.0), textureGrad(s, q, 0.1, 0.2)); }
