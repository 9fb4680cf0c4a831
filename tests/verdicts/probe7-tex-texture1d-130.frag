// texture1D is deprecated, not removed, in 1.30. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler1D s;
void main() {
    gl_FragColor = texture1D(s, 0.5);
}
