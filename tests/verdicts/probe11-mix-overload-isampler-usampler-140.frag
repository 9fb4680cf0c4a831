// user functions overloaded on isampler2DRect and usampler2DRect. GLSL 1.40 §6.1
// mesa: accept
#version 140
uniform isampler2DRect a;
uniform usampler2DRect b;
out vec4 c;
vec4 look(isampler2DRect t) { return vec4(texelFetch(t, ivec2(0))); }
vec4 look(usampler2DRect t) { return vec4(texelFetch(t, ivec2(0))); }
void main() { c = look(a) + look(b); }
