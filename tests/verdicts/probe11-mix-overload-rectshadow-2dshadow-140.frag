// user functions overloaded on sampler2DShadow and sampler2DRectShadow. GLSL 1.40 §6.1
// mesa: accept
#version 140
uniform sampler2DShadow a;
uniform sampler2DRectShadow b;
out vec4 c;
float look(sampler2DShadow t) { return texture(t, vec3(0.5)); }
float look(sampler2DRectShadow t) { return texture(t, vec3(0.5)); }
void main() { c = vec4(look(a) + look(b)); }
