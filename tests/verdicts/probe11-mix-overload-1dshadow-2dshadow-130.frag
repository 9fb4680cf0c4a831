// user functions overloaded on sampler1DShadow and sampler2DShadow. GLSL 1.30 §6.1
// mesa: accept
#version 130
uniform sampler1DShadow a;
uniform sampler2DShadow b;
out vec4 c;
float look(sampler1DShadow t) { return texture(t, vec3(0.5)); }
float look(sampler2DShadow t) { return texture(t, vec3(0.5)); }
void main() { c = vec4(look(a) + look(b)); }
