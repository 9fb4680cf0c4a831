// `double d = gl_VertexID;` converts int to double implicitly (§4.1.10). GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
void main() {
    double d = gl_VertexID;
    gl_Position = vec4(float(d));
}
