// layout(binding) on a sampler needs GLSL 4.20 or GL_ARB_shading_language_420pack. GLSL 4.20 §4.4.5 "Opaque-Uniform Layout Qualifiers"
// mesa: reject: 0:5(8): error: unrecognized layout identifier `binding'
#version 410
out vec4 c;
layout(binding = 1) uniform sampler2D s;
void main() {
    c = texture(s, vec2(0.5));
}
