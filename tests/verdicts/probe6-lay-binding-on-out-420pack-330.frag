// `layout(binding = N)` on a fragment output is an error. GLSL 4.20 §4.4.5
// mesa: reject: 0:5(1): error: the "binding" qualifier only applies to uniforms and shader storage buffer objects
#version 330
#extension GL_ARB_shading_language_420pack : require
layout(binding = 0) out vec4 color;
void main() { color = vec4(1.0); }
