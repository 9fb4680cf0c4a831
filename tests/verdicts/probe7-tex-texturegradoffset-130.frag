// textureGradOffset(sampler2D, vec2, vec2, vec2, ivec2). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = textureGradOffset(s, vec2(0.5), vec2(0.01), vec2(0.01), ivec2(1));
}
