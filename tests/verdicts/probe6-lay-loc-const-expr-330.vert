// A `const int` as a location: layout values are integer literals until 4.40. GLSL 3.30 §4.3.8
// mesa: reject: 0:5(8): error: compile-time constant expressions require GLSL 4.40 or ARB_enhanced_layouts
#version 330
const int L = 1;
layout(location = L) in vec4 p;
void main() { gl_Position = p; }
