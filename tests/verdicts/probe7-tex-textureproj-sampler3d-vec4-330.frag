// textureProj(sampler3D, vec4). GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler3D s;
void main() {
    c = textureProj(s, vec4(0.5, 0.5, 0.5, 1.0));
}
