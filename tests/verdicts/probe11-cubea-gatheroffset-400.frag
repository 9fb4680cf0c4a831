// textureGatherOffset has no cube-array form. GLSL 4.00 §8.9.3
// mesa: reject: 0:7(19): error: no matching function for call to `textureGatherOffset(samplerCubeArray, vec4, ivec2)'; candidates are:
#version 400
uniform samplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = textureGatherOffset(s, q, ivec2(1)); }
