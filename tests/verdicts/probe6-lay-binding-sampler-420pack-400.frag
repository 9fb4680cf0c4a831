// `layout(binding = 2)` on a sampler with GL_ARB_shading_language_420pack. GLSL 4.20 §4.4.5
// mesa: accept
#version 400
#extension GL_ARB_shading_language_420pack : require
layout(binding = 2) uniform sampler2D t;
out vec4 color;
void main() { color = texture(t, vec2(0.5)); }
