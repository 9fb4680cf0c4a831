// an element of a sampler array chosen by a constant passed to a user function. GLSL 4.00 §6.1
// mesa: accept
#version 400
uniform sampler2D s[2];
in vec2 q;
out vec4 c;
vec4 look(sampler2D t) { return texture(t, q); }
void main() { c = look(s[1]) + look(s[0]); }
