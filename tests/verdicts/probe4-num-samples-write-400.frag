// gl_NumSamples is a uniform: writing it is an error.
// mesa: reject: 0:6(2): error: assignment to read-only variable 'gl_NumSamples'
#version 400
out vec4 c;
void main() {
    gl_NumSamples = 2;
    c = vec4(1.0);
}
