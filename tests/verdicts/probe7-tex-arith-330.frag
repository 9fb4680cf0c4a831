// A sampler as an operand of +. GLSL 3.30 §4.1.7 "Samplers"
// mesa: reject: 0:8(14): error: operands to arithmetic operators must be numeric
#version 330
out vec4 c;
uniform sampler2D a;
uniform sampler2D b;
void main() {
    c = texture(a + b, vec2(0.5));
}
