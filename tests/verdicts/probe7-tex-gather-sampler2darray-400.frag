// textureGather(sampler2DArray, vec3). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2DArray s;
void main() {
    c = textureGather(s, vec3(0.5, 0.5, 1.0));
}
