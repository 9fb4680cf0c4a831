// texture on sampler2DRect takes a vec2, not a vec3. GLSL 1.40 §8.7
// mesa: reject: 0:6(19): error: no matching function for call to `texture(sampler2DRect, vec3)'; candidates are:
#version 140
uniform sampler2DRect s;
out vec4 c;
void main() { c = texture(s, vec3(1.0)); }
