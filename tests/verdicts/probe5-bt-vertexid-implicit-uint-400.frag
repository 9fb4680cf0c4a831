// `uint u = gl_VertexID;`: the implicit int-to-uint conversion is GLSL 4.00's (§4.1.10). GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    c = vec4(1.0);
}
