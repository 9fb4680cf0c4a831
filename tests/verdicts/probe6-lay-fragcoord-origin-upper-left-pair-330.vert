// A `layout(origin_upper_left)` gl_FragCoord redeclaration linked with a vertex shader. GLSL 3.30 §4.3.8.1
// mesa: accept
#version 330
void main() { gl_Position = vec4(0.0); }
