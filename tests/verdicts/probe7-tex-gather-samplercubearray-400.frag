// textureGather(samplerCubeArray, vec4). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform samplerCubeArray s;
void main() {
    c = textureGather(s, vec4(0.0, 0.0, 1.0, 0.0));
}
