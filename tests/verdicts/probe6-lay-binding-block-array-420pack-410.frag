// `layout(binding = 2)` on an array of uniform blocks (bindings 2 and 3) with 420pack. GLSL 4.20 §4.4.5
// mesa: accept
#version 410
#extension GL_ARB_shading_language_420pack : require
layout(binding = 2) uniform B { vec4 a; } b[2];
out vec4 color;
void main() { color = b[0].a + b[1].a; }
