// gl_SampleMask[0] = ~gl_SampleMaskIn[0]: int complement. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    gl_SampleMask[0] = ~gl_SampleMaskIn[0];
    c = vec4(1.0);
}
