// `gl_VertexID == 0u` compares an int with a uint: allowed only with 4.00's implicit conversions (§4.1.10). GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    c = vec4(1.0);
}
