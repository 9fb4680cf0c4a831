// gl_SampleID passed to `float f(in int x)`. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
float f(in int x) { return float(x * 2); }
void main() {
    c = vec4(f(gl_SampleID));
}
