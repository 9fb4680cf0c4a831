// gl_SampleMaskIn is an input: writing it is an error.
// mesa: reject: 0:6(2): error: assignment to read-only variable 'gl_SampleMaskIn'
#version 400
out vec4 c;
void main() {
    gl_SampleMaskIn[0] = 1;
    c = vec4(1.0);
}
