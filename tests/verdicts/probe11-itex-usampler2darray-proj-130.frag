// textureProj has no usampler2DArray form. GLSL 1.30 §8.7
// mesa: reject: 0:7(24): error: no matching function for call to `textureProj(usampler2DArray, vec4)'; candidates are:
#version 130
uniform usampler2DArray s;
in vec4 q;
out vec4 c;
void main() { c = vec4(textureProj(s, q)); }
