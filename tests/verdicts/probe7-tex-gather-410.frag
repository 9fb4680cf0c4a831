// textureGather(sampler2D, vec2, int comp) in 4.10. GLSL 4.10 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 410
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureGather(s, vec2(0.5), 0) + textureGather(s, vec2(0.5));
}
