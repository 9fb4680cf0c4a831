// A uniform block with a binding in one stage and none in the other. GLSL 4.20 §4.4.5
// mesa: reject: error: buffer block `B' has mismatching definitions
#version 410
#extension GL_ARB_shading_language_420pack : require
layout(binding = 1) uniform B { vec4 a; };
void main() { gl_Position = a; }
