// Redeclaring gl_FragCoord with a layout after it has been used is an error. GLSL 1.50 §4.3.8.1
// mesa: reject: 0:6(1): error: gl_FragCoord used before its first redeclaration in fragment shader
#version 150
out vec4 color;
vec4 f() { return gl_FragCoord; }
layout(origin_upper_left) in vec4 gl_FragCoord;
void main() { color = f(); }
