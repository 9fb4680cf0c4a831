// texture2DRectProjGradARB with vec3 and vec4 coordinates. ARB_shader_texture_lod
// mesa: accept
#version 120
#extension GL_ARB_texture_rectangle : enable
#extension GL_ARB_shader_texture_lod : require
uniform sampler2DRect s;
uniform vec4 q;
void main() { gl_FragColor = texture2DRectProjGradARB(s, q.xyz, vec2(1.0), vec2(1.0)) + texture2DRectProjGradARB(s, q, dFdx(q.xy), dFdy(q.xy)); }
