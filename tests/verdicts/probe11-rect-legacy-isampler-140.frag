// texture2DRect has no isampler2DRect form. ARB_texture_rectangle
// mesa: reject: 0:6(24): error: no matching function for call to `texture2DRect(isampler2DRect, vec2)'; candidates are:
#version 140
uniform isampler2DRect s;
out vec4 c;
void main() { c = vec4(texture2DRect(s, vec2(1.0))); }
