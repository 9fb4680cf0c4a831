// A `layout(pixel_center_integer)` gl_FragCoord redeclaration linked with a vertex shader: gl_FragCoord is a built-in input, not a varying. GLSL 1.50 §4.3.8.1
// mesa: accept
#version 150
void main() { gl_Position = vec4(0.0); }
