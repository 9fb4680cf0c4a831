// textureOffset on sampler1DArrayShadow with a bias. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform sampler1DArrayShadow s;
in vec3 q;
out vec4 c;
void main() { c = vec4(textureOffset(s, q, 1, 0.5)); }
