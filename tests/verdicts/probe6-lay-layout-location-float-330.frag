// `layout(location = 1.0)`: a location is an integer. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(8): error: compile-time constant expressions require GLSL 4.40 or ARB_enhanced_layouts
#version 330
layout(location = 1.0) out vec4 color;
void main() { color = vec4(1.0); }
