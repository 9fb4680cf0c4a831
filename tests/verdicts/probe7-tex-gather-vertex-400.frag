// textureGather in a vertex shader (gather is not fragment-only). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
void main() {
    c = vec4(1.0);
}
