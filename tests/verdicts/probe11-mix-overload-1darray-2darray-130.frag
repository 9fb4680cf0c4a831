// user functions overloaded on sampler1DArray and sampler2DArray. GLSL 1.30 §6.1
// mesa: accept
#version 130
uniform sampler1DArray a;
uniform sampler2DArray b;
out vec4 c;
vec4 look(sampler1DArray t) { return texture(t, vec2(0.5)); }
vec4 look(sampler2DArray t) { return texture(t, vec3(0.5)); }
void main() { c = look(a) + look(b); }
