// `layout(shared, row_major)` uniform block in 4.10. GLSL 4.10 §4.3.8.3
// mesa: accept
#version 410
layout(shared, row_major) uniform B { mat2x4 m; };
out vec4 color;
void main() { color = m * vec2(1.0); }
