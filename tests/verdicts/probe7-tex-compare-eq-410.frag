// Comparing samplers with == in 4.10: "opaque variables are not allowed to be operands in expressions". GLSL 4.10 §4.1.7 "Samplers"
// mesa: reject: 0:8(14): error: opaque type comparisons forbidden
#version 410
out vec4 c;
uniform sampler2D a;
uniform sampler2D b;
void main() {
    bool same = a == b;
    c = texture(a, vec2(0.5)) * float(same);
}
