// a ?: whose operands are samplers. GLSL 4.00 §4.1.7
// mesa: reject: 0:8(27): error: variables of type sampler2D cannot be operands of the ?: operator
#version 400
uniform sampler2D s[2];
uniform bool b;
in vec2 q;
out vec4 c;
void main() { c = texture(b ? s[0] : s[1], q); }
