// texture on samplerCubeArray takes a vec4. GLSL 4.00 §8.9
// mesa: reject: 0:7(19): error: no matching function for call to `texture(samplerCubeArray, vec3)'; candidates are:
#version 400
uniform samplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = texture(s, q.xyz); }
