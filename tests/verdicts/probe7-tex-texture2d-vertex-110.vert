// texture2D without bias in a vertex shader (implicit lod 0). GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
uniform sampler2D s;
void main() {
    gl_Position = texture2D(s, vec2(0.5));
}
