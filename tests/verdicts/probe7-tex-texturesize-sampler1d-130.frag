// textureSize(sampler1D, int) returns int. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler1D s;
void main() {
    int z = textureSize(s, 0);
    gl_FragColor = vec4(float(z));
}
