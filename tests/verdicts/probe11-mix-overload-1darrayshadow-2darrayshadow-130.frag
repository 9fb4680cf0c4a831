// user functions overloaded on sampler1DArrayShadow and sampler2DArrayShadow. GLSL 1.30 §6.1
// mesa: accept
#version 130
uniform sampler1DArrayShadow a;
uniform sampler2DArrayShadow b;
out vec4 c;
float look(sampler1DArrayShadow t) { return texture(t, vec3(0.5)); }
float look(sampler2DArrayShadow t) { return texture(t, vec4(0.5)); }
void main() { c = vec4(look(a) + look(b)); }
