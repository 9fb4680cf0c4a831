// texelFetch has no cube-array form. GLSL 4.00 §8.9
// mesa: reject: 0:6(24): error: no matching function for call to `texelFetch(isamplerCubeArray, ivec3, int)'; candidates are:
#version 400
uniform isamplerCubeArray s;
out vec4 c;
void main() { c = vec4(texelFetch(s, ivec3(0), 0)); }
