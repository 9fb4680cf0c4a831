// `layout(std140)` uniform block in 4.00. GLSL 4.00 §4.3.8.3
// mesa: accept
#version 400
layout(std140) uniform B { vec4 a; mat3 m; };
out vec4 color;
void main() { color = a + vec4(m[1], 0.0); }
