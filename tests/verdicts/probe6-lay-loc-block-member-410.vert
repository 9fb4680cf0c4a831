// `layout(location = N)` on an output block member needs 4.40 / GL_ARB_enhanced_layouts. GLSL 4.10 §4.3.8
// mesa: accept
#version 410
out V { layout(location = 1) vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
