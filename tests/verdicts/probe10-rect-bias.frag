// texture on a rectangle sampler takes no bias. GLSL 1.40 §8.7
// mesa: reject: 0:6(19): error: no matching function for call to `texture(sampler2DRect, vec2, float)'; candidates are:
#version 140
uniform sampler2DRect s;
out vec4 c;
void main() { c = texture(s, vec2(1.0), 1.0); }
