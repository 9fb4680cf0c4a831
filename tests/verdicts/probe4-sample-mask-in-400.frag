// gl_SampleMaskIn is an `int` array of the covered samples (GLSL 4.00 §7.1).
// mesa: accept
#version 400
out vec4 c;
void main() {
    int m = gl_SampleMaskIn[0] & 15;
    c = vec4(float(m));
}
