// A `row_major` `mat3x2` member. GLSL 3.30 §4.3.8.3
// mesa: accept
#version 330
uniform B { layout(row_major) mat3x2 m; };
out vec4 color;
void main() { color = vec4(m[2], 0.0, 1.0); }
