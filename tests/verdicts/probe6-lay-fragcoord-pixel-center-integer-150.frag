// Redeclaring `layout(pixel_center_integer) in vec4 gl_FragCoord;` in 1.50. GLSL 1.50 §4.3.8.1
// mesa: accept
#version 150
layout(pixel_center_integer) in vec4 gl_FragCoord;
out vec4 color;
void main() { color = gl_FragCoord; }
