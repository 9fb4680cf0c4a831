// textureGatherOffset(sampler2DArray, vec3, ivec2). GLSL 4.10 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 410
out vec4 c;
uniform sampler2DArray s;
void main() {
    c = textureGatherOffset(s, vec3(0.5, 0.5, 1.0), ivec2(-1, 1));
}
