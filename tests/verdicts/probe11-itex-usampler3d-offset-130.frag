// textureOffset on usampler3D (a filtered integer 3D lookup). GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform usampler3D s;
in vec3 q;
out vec4 c;
void main() { c = vec4(textureOffset(s, q, ivec3(1))); }
