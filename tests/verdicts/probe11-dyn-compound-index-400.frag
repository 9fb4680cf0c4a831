// a sampler-array index that is an expression with side effects. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform sampler2D s[4];
uniform int k;
in vec2 q;
out vec4 c;
void main() { int i = k; c = texture(s[i++ & 3], q) + texture(s[i & 3], q); }
