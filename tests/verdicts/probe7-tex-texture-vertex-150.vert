// texture without bias in a vertex shader. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
uniform sampler2D s;
void main() {
    gl_Position = texture(s, vec2(0.5));
}
