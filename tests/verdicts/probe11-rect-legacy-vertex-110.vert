// texture2DRect and shadow2DRect in a vertex shader. ARB_texture_rectangle
// mesa: accept
#version 110
#extension GL_ARB_texture_rectangle : enable
uniform sampler2DRect s;
uniform sampler2DRectShadow t;
attribute vec4 a;
varying vec4 v;
void main() { v = texture2DRect(s, a.xy) + shadow2DRectProj(t, a); gl_Position = a; }
