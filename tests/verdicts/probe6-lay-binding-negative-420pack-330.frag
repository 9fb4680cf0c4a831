// A negative binding is an error. GLSL 4.20 §4.4.5
// mesa: reject: 0:5(8): error: compile-time constant expressions require GLSL 4.40 or ARB_enhanced_layouts
#version 330
#extension GL_ARB_shading_language_420pack : require
layout(binding = -1) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
