// shadow2DRectProj on sampler2DRectShadow in GLSL 1.10. ARB_texture_rectangle
// mesa: accept
#version 110
#extension GL_ARB_texture_rectangle : enable
uniform sampler2DRectShadow s;
void main() { gl_FragColor = shadow2DRectProj(s, vec4(2.0, 2.0, 0.5, 2.0)) * shadow2DRect(s, vec3(1.0, 1.0, 0.5)); }
