// `layout(column_major)` on a uniform block. GLSL 1.50 §4.3.8.3 "Uniform Block Layout Qualifiers"
// mesa: accept
#version 150
layout(column_major) uniform B { mat4 m; };
out vec4 color;
void main() { color = m * vec4(1.0); }
