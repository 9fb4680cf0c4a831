// An std140 block with `mat2x3`, `mat3` and a trailing float. GLSL 4.10 §4.3.8.3
// mesa: accept
#version 410
layout(std140) uniform B { mat2x3 a; mat3 b; float f; };
out vec4 color;
void main() { color = vec4(a * vec2(1.0) + b[0], f); }
