// gl_NumSamples - 1 and the implicit int-to-uint `uint u = gl_NumSamples;`. GLSL 4.00 §7.4 "Built-In Uniform State"
// mesa: accept
#version 400
out vec4 c;
void main() {
    int k = gl_NumSamples - 1;
    uint u = gl_NumSamples;
    c = vec4(float(k), float(u), 0.0, 1.0);
}
