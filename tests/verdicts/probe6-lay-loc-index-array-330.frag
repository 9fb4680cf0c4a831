// An output array with `index = 1` (dual-source). GLSL 3.30 §4.3.8.2
// mesa: accept
#version 330
layout(location = 0) out vec4 color;
layout(location = 0, index = 1) out vec4 second[2];
void main() { color = vec4(1.0); second[0] = vec4(0.5); second[1] = vec4(0.2); }
