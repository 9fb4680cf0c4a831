// `layout(std140) uniform;` sets the default packing for later blocks. GLSL 1.40 §4.3.5.1
// mesa: accept
#version 140
layout(std140) uniform;
uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
