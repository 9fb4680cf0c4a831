// gl_SampleMask is an `int` array output (GLSL 4.00 §7.1).
// mesa: accept
#version 400
out vec4 c;
void main() {
    gl_SampleMask[0] = 3;
    c = vec4(1.0);
}
