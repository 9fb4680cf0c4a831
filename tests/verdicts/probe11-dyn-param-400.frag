// an element of a sampler array chosen at run time passed to a user function. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform sampler2D s[2];
uniform int k;
in vec2 q;
out vec4 c;
vec4 look(sampler2D t) { return texture(t, q); }
void main() { c = look(s[k]); }
