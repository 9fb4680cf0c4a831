// A member of an anonymous block in one stage and a loose uniform of the same name in the other. GLSL 1.50 §4.3.7
// mesa: reject: error: declarations for uniform `x` are inside block `B` and outside a block
#version 150
uniform vec4 x;
out vec4 color;
void main() { color = x; }
