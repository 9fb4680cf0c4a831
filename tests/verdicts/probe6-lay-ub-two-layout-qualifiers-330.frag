// Two `layout(...)` qualifiers on one declaration need 4.20 / GL_ARB_shading_language_420pack: an error in 3.30. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(1): error: duplicate layout(...) qualifiers
#version 330
layout(std140) layout(row_major) uniform B { mat4 m; };
out vec4 color;
void main() { color = m * vec4(1.0); }
