// `layout(column_major)` on a float member of a uniform block. GLSL 4.10 §4.3.8.3
// mesa: accept
#version 410
uniform B { layout(column_major) float f; };
out vec4 color;
void main() { color = vec4(f); }
