// texture on sampler1DShadow with a bias, and textureOffset with a bias. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform sampler1DShadow s;
in vec3 q;
out vec4 c;
void main() { c = vec4(texture(s, q, 1.0) + textureOffset(s, q, 1, -1.0)); }
