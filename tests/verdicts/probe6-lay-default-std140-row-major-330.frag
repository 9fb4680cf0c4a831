// `layout(std140, row_major) uniform;` default declaration. GLSL 3.30 §4.3.8.3
// mesa: accept
#version 330
layout(std140, row_major) uniform;
uniform B { mat4 m; };
out vec4 color;
void main() { color = m * vec4(1.0); }
