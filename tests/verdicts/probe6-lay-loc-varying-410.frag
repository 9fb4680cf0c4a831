// Locations on varyings in 4.10. GLSL 4.10 §4.3.8.1, §4.3.8.2
// mesa: accept
#version 410
layout(location = 1) in vec4 v;
out vec4 color;
void main() { color = v; }
