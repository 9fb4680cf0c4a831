// `layout()` with no qualifier is a syntax error. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(8): error: syntax error, unexpected ')'
#version 330
layout() uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
