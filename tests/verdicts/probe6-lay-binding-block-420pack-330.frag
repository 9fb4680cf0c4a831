// `layout(std140, binding = 1)` on a uniform block with GL_ARB_shading_language_420pack. GLSL 4.20 §4.4.5
// mesa: accept
#version 330
#extension GL_ARB_shading_language_420pack : require
layout(std140, binding = 1) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
