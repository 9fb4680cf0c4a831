// user functions overloaded on sampler2D and sampler2DRect. GLSL 1.40 §6.1
// mesa: accept
#version 140
uniform sampler2D a;
uniform sampler2DRect b;
out vec4 c;
vec4 look(sampler2D t) { return texture(t, vec2(0.5)); }
vec4 look(sampler2DRect t) { return texture(t, vec2(textureSize(t)) * 0.5); }
void main() { c = look(a) + look(b); }
