// `layout(location = 0x1)`: a hexadecimal integer literal as a location. GLSL 3.30 §4.3.8
// mesa: accept
#version 330
layout(location = 0x1) out vec4 color;
void main() { color = vec4(1.0); }
