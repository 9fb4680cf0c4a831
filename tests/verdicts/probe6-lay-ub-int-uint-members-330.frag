// Integer members of a uniform block. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
uniform B { int i; uint u; ivec2 iv; uvec3 uv; };
out vec4 color;
void main() { color = vec4(float(i), float(u), float(iv.x), float(uv.z)); }
