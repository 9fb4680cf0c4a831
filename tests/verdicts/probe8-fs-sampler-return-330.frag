// A function returning `sampler2D` (GLSL 3.30 §4.1.7 "Samplers": samplers may only be uniforms or function parameters)
// mesa: reject: 0:6(11): error: function `pick' return type can't contain an opaque type
#version 330
out vec4 c;
uniform sampler2D s;
sampler2D pick() { return s; }
void main() { c = texture(pick(), vec2(0.5)); }
