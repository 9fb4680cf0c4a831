// textureOffset has no cube-array form. GLSL 4.00 §8.9
// mesa: reject: 0:7(19): error: no matching function for call to `textureOffset(samplerCubeArray, vec4, ivec3)'; candidates are:
#version 400
uniform samplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = textureOffset(s, q, ivec3(1)); }
