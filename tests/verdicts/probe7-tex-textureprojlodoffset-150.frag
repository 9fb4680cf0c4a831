// textureProjLodOffset(sampler2D, vec3, float, ivec2). GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureProjLodOffset(s, vec3(0.5, 0.5, 1.0), 0.0, ivec2(1));
}
