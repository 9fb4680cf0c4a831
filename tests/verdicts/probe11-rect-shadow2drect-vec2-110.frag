// shadow2DRect takes a vec3. ARB_texture_rectangle
// mesa: reject: 0:6(30): error: no matching function for call to `shadow2DRect(sampler2DRectShadow, vec2)'; candidates are:
#version 110
#extension GL_ARB_texture_rectangle : enable
uniform sampler2DRectShadow s;
void main() { gl_FragColor = shadow2DRect(s, vec2(1.0)); }
