// gl_SampleMaskIn is read-only: assigning an element is an error. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: reject: 0:6(2): error: assignment to read-only variable 'gl_SampleMaskIn'
#version 400
out vec4 c;
void main() {
    gl_SampleMaskIn[0] = 1;
    c = vec4(1.0);
}
