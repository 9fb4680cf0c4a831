// `layout(row_major)` on a matrix-array block member. GLSL 4.00 §4.3.8.3
// mesa: accept
#version 400
uniform B { layout(row_major) mat3x2 m[2]; };
out vec4 color;
void main() { color = vec4(m[1] * vec3(1.0), 0.0, 1.0); }
