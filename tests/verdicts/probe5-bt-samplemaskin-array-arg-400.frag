// the whole gl_SampleMaskIn passed to `float f(int m[1])`. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
float f(int m[1]) { return float(m[0]); }
void main() {
    c = vec4(f(gl_SampleMaskIn));
}
