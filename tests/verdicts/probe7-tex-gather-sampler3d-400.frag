// There is no textureGather for sampler3D. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: reject: 0:7(6): error: no matching function for call to `textureGather(sampler3D, vec3)'; candidates are:
#version 400
out vec4 c;
uniform sampler3D s;
void main() {
    c = textureGather(s, vec3(0.5));
}
