// gl_SampleMask is an output, and an output can be read back after it is written.
// mesa: accept
#version 400
out vec4 c;
void main() {
    gl_SampleMask[0] = gl_SampleMaskIn[0];
    c = vec4(float(gl_SampleMask[0]));
}
