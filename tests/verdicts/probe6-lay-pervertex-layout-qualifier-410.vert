// `layout(std140)` on a gl_PerVertex redeclaration is an error. GLSL 4.10 §7.1
// mesa: reject: 0:0(0): error: invalid qualifier for block 'gl_PerVertex': std140
#version 410
layout(std140) out gl_PerVertex { vec4 gl_Position; };
void main() { gl_Position = vec4(0.0); }
