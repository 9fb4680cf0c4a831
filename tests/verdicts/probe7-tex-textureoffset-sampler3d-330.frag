// textureOffset(sampler3D, vec3, ivec3). GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler3D s;
void main() {
    c = textureOffset(s, vec3(0.5), ivec3(1, 0, -1));
}
