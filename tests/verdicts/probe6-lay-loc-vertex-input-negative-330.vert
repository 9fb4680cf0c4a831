// A negative location is an error. GLSL 3.30 §4.3.8.1
// mesa: reject: 0:4(8): error: compile-time constant expressions require GLSL 4.40 or ARB_enhanced_layouts
#version 330
layout(location = -1) in vec4 p;
void main() { gl_Position = p; }
