// textureLod on isamplerCube (a filtered integer cube lookup). GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform isamplerCube s;
in vec3 q;
out vec4 c;
void main() { c = vec4(textureLod(s, q, 0.0)); }
