// `layout(location = 0, location = 1)`: the last occurrence wins. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(22): error: duplicate layout qualifiers used
#version 330
layout(location = 0, location = 1) out vec4 color;
void main() { color = vec4(1.0); }
