// texture2DRect does not take a sampler2D. ARB_texture_rectangle
// mesa: reject: 0:5(30): error: no matching function for call to `texture2DRect(sampler2D, vec2)'; candidates are:
#version 110
uniform sampler2D s;
void main() { gl_FragColor = texture2DRect(s, vec2(1.0)); }
