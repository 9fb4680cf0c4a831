// textureQueryLod has no rectangle form. GLSL 4.00 §8.9
// mesa: reject: 0:6(24): error: no matching function for call to `textureQueryLod(sampler2DRect, vec2)'; candidates are:
#version 400
uniform sampler2DRect s;
out vec4 c;
void main() { c = vec4(textureQueryLod(s, vec2(1.0)), 0.0, 1.0); }
