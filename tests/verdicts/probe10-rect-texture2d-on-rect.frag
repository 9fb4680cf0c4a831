// texture2D does not take a rectangle sampler. ARB_texture_rectangle
// mesa: reject: 0:5(30): error: no matching function for call to `texture2D(sampler2DRect, vec2)'; candidates are:
#version 110
uniform sampler2DRect s;
void main() { gl_FragColor = texture2D(s, vec2(1.0)); }
