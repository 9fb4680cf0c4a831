// gl_SampleMask[0] passed to an `out int` parameter. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void g(out int x) { x = 3; }
void main() {
    g(gl_SampleMask[0]);
    c = vec4(1.0);
}
