// A sampler as an `in` parameter (GLSL §4.1.7 "Samplers": samplers can be function parameters)
// mesa: accept
#version 110
uniform sampler2D s;
vec4 look(sampler2D t, vec2 p) { return texture2D(t, p); }
void main() { gl_FragColor = look(s, vec2(0.5)); }
