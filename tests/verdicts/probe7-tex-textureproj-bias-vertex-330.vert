// textureProj with a bias in a vertex shader (bias forms are fragment-only). GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(16): error: no matching function for call to `textureProj(sampler2D, vec3, float)'; candidates are:
#version 330
uniform sampler2D s;
void main() {
    gl_Position = textureProj(s, vec3(0.5, 0.5, 1.0), 0.5);
}
