// gl_SampleMask[0] = 1 << gl_SampleID. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    gl_SampleMask[0] = 1 << gl_SampleID;
    c = vec4(1.0);
}
