// Varyings matched by location with different names in the two stages. GLSL 4.10 §4.3.8.1
// mesa: accept
#version 410
layout(location = 0) in vec4 b;
out vec4 color;
void main() { color = b; }
