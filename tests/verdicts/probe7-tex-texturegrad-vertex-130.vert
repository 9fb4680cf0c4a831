// textureGrad in a vertex shader (explicit derivatives). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_Position = textureGrad(s, vec2(0.5), vec2(0.01), vec2(0.01));
}
