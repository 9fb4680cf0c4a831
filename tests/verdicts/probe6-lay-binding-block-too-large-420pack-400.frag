// A uniform block binding beyond GL_MAX_UNIFORM_BUFFER_BINDINGS is an error. GLSL 4.20 §4.4.5
// mesa: reject: 0:0(0): error: layout(binding = 1000) for 1 UBOs exceeds the maximum number of UBO binding points (90)
#version 400
#extension GL_ARB_shading_language_420pack : require
layout(binding = 1000) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
