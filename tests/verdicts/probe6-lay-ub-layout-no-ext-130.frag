// `layout(std140) uniform B` in 1.30 without GL_ARB_uniform_buffer_object is an error. GLSL 1.30 (no layout qualifiers)
// mesa: reject: 0:4(1): error: syntax error, unexpected NEW_IDENTIFIER
#version 130
layout(std140) uniform B { vec4 a; };
void main() { gl_FragColor = a; }
