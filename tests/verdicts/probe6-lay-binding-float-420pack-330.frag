// `layout(binding = N)` on a non-opaque loose uniform is an error. GLSL 4.20 §4.4.5
// mesa: reject: 0:5(1): error: the "binding" qualifier only applies to uniform blocks, storage blocks, opaque variables, or arrays thereof
#version 330
#extension GL_ARB_shading_language_420pack : require
layout(binding = 0) uniform float f;
out vec4 color;
void main() { color = vec4(f); }
