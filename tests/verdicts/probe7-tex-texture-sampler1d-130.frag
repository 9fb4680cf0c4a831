// texture(sampler1D, float). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler1D s;
void main() {
    gl_FragColor = texture(s, 0.5);
}
