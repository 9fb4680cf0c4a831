// `layout(location = 0, index = 1)` in 4.10. GLSL 4.10 §4.3.8.2
// mesa: accept
#version 410
layout(location = 0) out vec4 color;
layout(location = 0, index = 1) out vec4 second;
void main() { color = vec4(1.0); second = vec4(0.5); }
