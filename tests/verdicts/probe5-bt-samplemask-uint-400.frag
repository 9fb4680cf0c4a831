// `gl_SampleMask[0] = 0xFu;`: no implicit uint-to-int conversion. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: reject: 0:6(2): error: value of type uint cannot be assigned to variable of type int
#version 400
out vec4 c;
void main() {
    gl_SampleMask[0] = 0xFu;
    c = vec4(1.0);
}
