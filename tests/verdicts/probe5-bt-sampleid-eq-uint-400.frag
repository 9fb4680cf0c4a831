// `gl_SampleID == 0u`: int converts to uint implicitly in 4.00. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    bool b = gl_SampleID == 0u;
    c = vec4(float(b));
}
