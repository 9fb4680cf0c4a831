// A sampler binding beyond GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS is an error. GLSL 4.20 §4.4.5
// mesa: reject: 0:5(1): error: layout(binding = 1000) for 1 samplers exceeds the maximum number of texture image units (192)
#version 400
#extension GL_ARB_shading_language_420pack : require
layout(binding = 1000) uniform sampler2D t;
out vec4 color;
void main() { color = texture(t, vec2(0.5)); }
