// textureSize of a rectangle sampler takes no level. GLSL 1.40 §8.7
// mesa: reject: 0:6(24): error: no matching function for call to `textureSize(sampler2DRect, int)'; candidates are:
#version 140
uniform sampler2DRect s;
out vec4 c;
void main() { c = vec4(textureSize(s, 0), 0.0, 1.0); }
