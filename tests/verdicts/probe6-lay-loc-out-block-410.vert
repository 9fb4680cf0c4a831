// `layout(location = N)` on an output block needs 4.40 / GL_ARB_enhanced_layouts. GLSL 4.10 §4.3.8
// mesa: accept
#version 410
layout(location = 0) out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
