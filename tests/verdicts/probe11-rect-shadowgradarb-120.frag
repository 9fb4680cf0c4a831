// shadow2DRectGradARB and shadow2DRectProjGradARB. ARB_shader_texture_lod
// mesa: accept
#version 120
#extension GL_ARB_shader_texture_lod : require
uniform sampler2DRectShadow s;
uniform vec4 q;
void main() { gl_FragColor = shadow2DRectGradARB(s, q.xyz, vec2(1.0), vec2(1.0)) + shadow2DRectProjGradARB(s, q, vec2(1.0), vec2(1.0)); }
