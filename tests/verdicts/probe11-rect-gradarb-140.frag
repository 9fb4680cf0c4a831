// texture2DRectGradARB in a 1.40 core shader with GL_ARB_shader_texture_lod. ARB_shader_texture_lod
// mesa: accept
#version 140
#extension GL_ARB_shader_texture_lod : require
uniform sampler2DRect s;
out vec4 c;
void main() { c = texture2DRectGradARB(s, vec2(1.0), vec2(1.0), vec2(1.0)); }
