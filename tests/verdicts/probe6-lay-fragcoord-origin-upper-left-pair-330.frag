// A `layout(origin_upper_left)` gl_FragCoord redeclaration linked with a vertex shader. GLSL 3.30 §4.3.8.1
// mesa: accept
#version 330
layout(origin_upper_left) in vec4 gl_FragCoord;
out vec4 color;
void main() { color = gl_FragCoord; }
