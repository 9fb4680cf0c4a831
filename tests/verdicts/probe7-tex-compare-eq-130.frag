// Comparing samplers with ==: samplers are not operands of expressions. GLSL 1.30 §4.1.7 "Samplers"
// mesa: reject: 0:7(18): error: opaque type comparisons forbidden
#version 130
uniform sampler2D a;
uniform sampler2D b;
void main() {
    gl_FragColor = (a == b) ? texture(a, vec2(0.5)) : texture(b, vec2(0.5));
}
