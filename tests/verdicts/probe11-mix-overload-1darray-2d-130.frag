// user functions overloaded on sampler2D and sampler1DArray. GLSL 1.30 §6.1
// mesa: accept
#version 130
uniform sampler2D a;
uniform sampler1DArray b;
out vec4 c;
vec4 look(sampler2D t, vec2 p) { return texture(t, p); }
vec4 look(sampler1DArray t, vec2 p) { return texture(t, p); }
void main() { c = look(a, vec2(0.5)) + look(b, vec2(0.5)); }
