// `layout(binding = 1) uniform;` is not an allowed default declaration. GLSL 4.20 §4.4.5
// mesa: accept
#version 330
#extension GL_ARB_shading_language_420pack : require
layout(binding = 1) uniform;
uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
