// a function indexes a global sampler array with its parameter. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform sampler2D s[4];
uniform int k;
in vec2 q;
out vec4 c;
vec4 layer(int i) { return texture(s[i], q); }
void main() { c = layer(k) + layer(k ^ 1); }
