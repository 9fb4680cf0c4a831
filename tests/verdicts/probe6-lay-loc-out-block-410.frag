// `layout(location = N)` on an output block needs 4.40 / GL_ARB_enhanced_layouts. GLSL 4.10 §4.3.8
// mesa: accept
#version 410
layout(location = 0) in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
