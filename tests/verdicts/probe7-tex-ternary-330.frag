// A sampler as an operand of ?: (only indexing, member selection and parentheses take opaque operands). GLSL 3.30 §4.1.7 "Samplers"
// mesa: reject: 0:9(14): error: variables of type sampler2D cannot be operands of the ?: operator
#version 330
out vec4 c;
uniform sampler2D a;
uniform sampler2D b;
uniform bool k;
void main() {
    c = texture(k ? a : b, vec2(0.5));
}
