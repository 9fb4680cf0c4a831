// `uint u = gl_SampleID;`: int-to-uint is implicit in 4.00. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    uint u = gl_SampleID;
    c = vec4(float(u));
}
