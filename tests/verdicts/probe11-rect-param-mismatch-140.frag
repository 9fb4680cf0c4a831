// a sampler2D argument does not match a sampler2DRect parameter. GLSL 1.40 §6.1
// mesa: reject: 0:7(19): error: no matching function for call to `look(sampler2D)'; candidates are:
#version 140
uniform sampler2D a;
out vec4 c;
vec4 look(sampler2DRect t) { return texture(t, vec2(1.0)); }
void main() { c = look(a); }
