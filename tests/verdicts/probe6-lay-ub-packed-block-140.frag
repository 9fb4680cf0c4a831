// `layout(packed)` on a uniform block. GLSL 1.40 §4.3.5.1
// mesa: accept
#version 140
layout(packed) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
