// textureGatherOffsets has no samplerCube form. GLSL 4.00 §8.9.3
// mesa: reject: 0:8(19): error: no matching function for call to `textureGatherOffsets(samplerCube, vec3, ivec2[4])'; candidates are:
#version 400
uniform samplerCube s;
const ivec2 o[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
in vec3 q;
out vec4 c;
void main() { c = textureGatherOffsets(s, q, o); }
