// textureGather in a vertex shader (gather is not fragment-only). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
uniform sampler2D s;
void main() {
    gl_Position = textureGather(s, vec2(0.5));
}
