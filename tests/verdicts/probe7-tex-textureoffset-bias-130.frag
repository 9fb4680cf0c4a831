// textureOffset(sampler2D, vec2, ivec2, float bias). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = textureOffset(s, vec2(0.5), ivec2(1, 0), 1.0);
}
