// gl_SampleMask's size is ceil(gl_MaxSamples / 32): one int on every driver with 32 samples or fewer.
// mesa: accept
#version 400
out vec4 c;
void main() {
    gl_SampleMask[0] = -1;
    c = vec4(float(gl_SampleMaskIn.length()));
}
