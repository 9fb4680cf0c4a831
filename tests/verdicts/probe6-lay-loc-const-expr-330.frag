// A `const int` as a location: layout values are integer literals until 4.40. GLSL 3.30 §4.3.8
// mesa: reject: 0:5(8): error: compile-time constant expressions require GLSL 4.40 or ARB_enhanced_layouts
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
