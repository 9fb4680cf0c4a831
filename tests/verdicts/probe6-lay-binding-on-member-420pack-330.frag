// `layout(binding = N)` on a block member is an error. GLSL 4.20 §4.4.5
// mesa: reject: 0:5(38): error: binding layout qualifier cannot be applied to struct or interface block members
#version 330
#extension GL_ARB_shading_language_420pack : require
uniform B { layout(binding = 1) vec4 a; };
out vec4 color;
void main() { color = a; }
