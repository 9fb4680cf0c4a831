// float(gl_NumSamples) / 4.0. GLSL 4.00 §7.4 "Built-In Uniform State"
// mesa: accept
#version 400
out vec4 c;
void main() {
    float n = float(gl_NumSamples) / 4.0;
    c = vec4(n);
}
