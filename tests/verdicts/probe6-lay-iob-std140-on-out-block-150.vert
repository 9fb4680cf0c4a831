// `layout(std140)` on an output block is an error: packing applies to uniform blocks. GLSL 1.50 §4.3.8
// mesa: reject: 0:4(34): error: invalid qualifier for block 'V': std140
#version 150
layout(std140) out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
