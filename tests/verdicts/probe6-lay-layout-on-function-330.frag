// A layout qualifier on a function return type is an error. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(27): error: function `f' return type has qualifiers
#version 330
layout(location = 0) vec4 f() { return vec4(1.0); }
out vec4 color;
void main() { color = f(); }
