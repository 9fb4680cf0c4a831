// user functions overloaded on sampler1D and sampler2D. GLSL 1.30 §6.1
// mesa: accept
#version 130
uniform sampler1D a;
uniform sampler2D b;
out vec4 c;
vec4 look(sampler1D t) { return texture(t, 0.5); }
vec4 look(sampler2D t) { return texture(t, vec2(0.5)); }
void main() { c = look(a) + look(b); }
