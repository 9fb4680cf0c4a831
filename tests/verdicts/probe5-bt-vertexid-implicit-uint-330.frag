// `uint u = gl_VertexID;`: the implicit int-to-uint conversion is GLSL 4.00's (§4.1.10). GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:5(2): error: initializer of type int cannot be assigned to variable of type uint
#version 330
out vec4 c;
void main() {
    c = vec4(1.0);
}
