// `layout(std140)` on a uniform block. GLSL 1.40 §4.3.5.1 "Uniform Block Layout Qualifiers"
// mesa: accept
#version 140
layout(std140) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
