// layout(binding) on a sampler with GL_ARB_shading_language_420pack. ARB_shading_language_420pack
// mesa: accept
#version 410
#extension GL_ARB_shading_language_420pack : require
out vec4 c;
layout(binding = 1) uniform sampler2D s;
void main() {
    c = texture(s, vec2(0.5));
}
