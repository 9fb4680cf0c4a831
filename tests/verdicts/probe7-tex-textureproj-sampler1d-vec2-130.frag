// textureProj(sampler1D, vec2). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler1D s;
void main() {
    gl_FragColor = textureProj(s, vec2(0.5, 1.0));
}
