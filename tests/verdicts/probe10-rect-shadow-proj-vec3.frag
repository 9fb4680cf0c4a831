// textureProj on sampler2DRectShadow takes a vec4 only. GLSL 1.40 §8.7
// mesa: reject: 0:6(24): error: no matching function for call to `textureProj(sampler2DRectShadow, vec3)'; candidates are:
#version 140
uniform sampler2DRectShadow s;
out vec4 c;
void main() { c = vec4(textureProj(s, vec3(1.0, 1.0, 0.5))); }
