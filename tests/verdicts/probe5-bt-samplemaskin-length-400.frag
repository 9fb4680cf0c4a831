// gl_SampleMaskIn.length() * 32: int arithmetic on .length(). GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    int n = gl_SampleMaskIn.length() * 32;
    c = vec4(float(n));
}
