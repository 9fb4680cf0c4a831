// A `const int` as the binding: layout values are integer literals until 4.40. GL_ARB_shading_language_420pack
// mesa: reject: 0:6(8): error: compile-time constant expressions require GLSL 4.40 or ARB_enhanced_layouts
#version 410
#extension GL_ARB_shading_language_420pack : require
const int K = 2;
layout(binding = K) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
