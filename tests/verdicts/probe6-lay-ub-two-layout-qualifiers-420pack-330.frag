// Two `layout(...)` qualifiers on one declaration with GL_ARB_shading_language_420pack. GL_ARB_shading_language_420pack
// mesa: accept
#version 330
#extension GL_ARB_shading_language_420pack : require
layout(std140) layout(row_major) uniform B { mat4 m; };
out vec4 color;
void main() { color = m * vec4(1.0); }
