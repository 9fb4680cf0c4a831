// texture2DRectGradARB needs GL_ARB_shader_texture_lod. ARB_shader_texture_lod
// mesa: reject: 0:6(30): error: no function with name 'texture2DRectGradARB'
#version 110
#extension GL_ARB_texture_rectangle : enable
uniform sampler2DRect s;
void main() { gl_FragColor = texture2DRectGradARB(s, vec2(1.0), vec2(1.0), vec2(1.0)); }
