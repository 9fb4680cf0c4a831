// a sampler2DRect argument to a function taking sampler1DArray. GLSL 1.40 §6.1
// mesa: reject: 0:7(19): error: no matching function for call to `f(sampler2DRect)'; candidates are:
#version 140
uniform sampler2DRect r;
out vec4 c;
vec4 f(sampler1DArray t) { return texture(t, vec2(0.0)); }
void main() { c = f(r); }
