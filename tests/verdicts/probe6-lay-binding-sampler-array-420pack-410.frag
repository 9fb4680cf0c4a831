// `layout(binding = 0)` on a sampler array with 420pack. GLSL 4.20 §4.4.5
// mesa: accept
#version 410
#extension GL_ARB_shading_language_420pack : require
layout(binding = 0) uniform sampler2D t[2];
out vec4 color;
void main() { color = texture(t[0], vec2(0.5)) + texture(t[1], vec2(0.5)); }
