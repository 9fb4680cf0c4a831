// A local variable named like a block: the block name has no other use, so a local of that name is fine. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
uniform B { vec4 a; };
out vec4 color;
void main() { float B = 2.0; color = a * B; }
