// `uint u = gl_VertexID;`: the implicit int-to-uint conversion is GLSL 4.00's (§4.1.10). GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
void main() {
    uint u = gl_VertexID;
    gl_Position = vec4(float(u));
}
