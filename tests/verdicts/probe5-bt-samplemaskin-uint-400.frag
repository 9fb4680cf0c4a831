// uint(gl_SampleMaskIn[0]) and the implicit int-to-uint `uint v = gl_SampleMaskIn[0];`. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    uint u = uint(gl_SampleMaskIn[0]);
    uint v = gl_SampleMaskIn[0];
    c = vec4(float(u + v));
}
