// texture1DProj(sampler1D, vec4) (divides by the fourth component). GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
uniform sampler1D s;
void main() {
    gl_FragColor = texture1DProj(s, vec4(0.5, 0.0, 0.0, 1.0));
}
