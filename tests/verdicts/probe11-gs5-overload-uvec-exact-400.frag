// an exact-match overload wins over an int to uint conversion. GLSL 4.00 §6.1
// mesa: accept
#version 400
uniform ivec2 i;
out vec4 c;
float f(uvec2 x) { return 1.0; }
float f(ivec2 x) { return 2.0; }
float g(uvec2 x, float y) { return y; }
void main() { c = vec4(f(i), g(i, 1), f(uvec2(i)), 0.0); }
