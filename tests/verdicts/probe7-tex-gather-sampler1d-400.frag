// There is no textureGather for sampler1D. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: reject: 0:7(6): error: no matching function for call to `textureGather(sampler1D, float)'; candidates are:
#version 400
out vec4 c;
uniform sampler1D s;
void main() {
    c = textureGather(s, 0.5);
}
