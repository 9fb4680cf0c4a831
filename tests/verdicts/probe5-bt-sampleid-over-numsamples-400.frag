// float(gl_SampleID) / float(gl_NumSamples). GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    float f = float(gl_SampleID) / float(gl_NumSamples);
    c = vec4(f);
}
