// A textureGather component outside 0..3. GLSL 4.10 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 410
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureGather(s, vec2(0.5), -1);
}
