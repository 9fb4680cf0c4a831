// gl_SampleMask[0] |= 1 after a write. GLSL 4.10 §7.1 "Built-In Language Variables"
// mesa: accept
#version 410
out vec4 c;
void main() {
    gl_SampleMask[0] = 2;
    gl_SampleMask[0] |= 1;
    c = vec4(1.0);
}
