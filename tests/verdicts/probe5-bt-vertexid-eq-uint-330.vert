// `gl_VertexID == 0u` compares an int with a uint: allowed only with 4.00's implicit conversions (§4.1.10). GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:5(11): error: operands of `==' must have the same type
#version 330
void main() {
    bool b = gl_VertexID == 0u;
    gl_Position = vec4(b ? 1.0 : 0.0);
}
