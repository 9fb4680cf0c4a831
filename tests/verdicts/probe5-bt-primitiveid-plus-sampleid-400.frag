// gl_PrimitiveID % 4 + gl_SampleID: int arithmetic on two built-ins. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    int m = gl_PrimitiveID % 4 + gl_SampleID;
    c = vec4(float(m));
}
