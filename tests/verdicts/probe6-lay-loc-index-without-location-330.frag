// `layout(index = 1)` without a location. GLSL 3.30 §4.3.8.2
// mesa: reject: 0:5(1): error: explicit index requires explicit location
#version 330
layout(location = 0) out vec4 color;
layout(index = 1) out vec4 second;
void main() { color = vec4(1.0); second = vec4(0.5); }
