// A default `layout(column_major) uniform;` after a `row_major` block does not change that block. GLSL 4.00 §4.3.8.3
// mesa: accept
#version 400
layout(row_major) uniform A { mat4 m; };
layout(column_major) uniform;
uniform B { mat4 n; };
out vec4 color;
void main() { color = m * n * vec4(1.0); }
