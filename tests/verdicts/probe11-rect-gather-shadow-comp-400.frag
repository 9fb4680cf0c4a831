// textureGather on sampler2DRectShadow takes no component. GLSL 4.00 §8.9.3
// mesa: reject: 0:6(19): error: no matching function for call to `textureGather(sampler2DRectShadow, vec2, float, int)'; candidates are:
#version 400
uniform sampler2DRectShadow s;
out vec4 c;
void main() { c = textureGather(s, vec2(4.0), 0.5, 1); }
