// `uint u = gl_MaxDrawBuffers;`: int-to-uint is implicit in 4.00. GLSL 4.00 §7.3 "Built-In Constants"
// mesa: accept
#version 400
out vec4 c;
void main() {
    uint u = gl_MaxDrawBuffers;
    c = vec4(float(u));
}
