// textureSize(sampler2DArray, int) returns ivec3 (the layer count last). GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform sampler2DArray s;
void main() {
    ivec3 z = textureSize(s, 0);
    c = vec4(vec3(z), 1.0);
}
