// There is no textureGatherOffset for samplerCube. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: reject: 0:7(6): error: no matching function for call to `textureGatherOffset(samplerCube, vec3, ivec2)'; candidates are:
#version 400
out vec4 c;
uniform samplerCube s;
void main() {
    c = textureGatherOffset(s, vec3(0.0, 0.0, 1.0), ivec2(1));
}
