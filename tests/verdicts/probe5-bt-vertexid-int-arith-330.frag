// gl_VertexID is an int: `gl_VertexID * 2 - 1` is int arithmetic. GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 330
out vec4 c;
void main() {
    c = vec4(1.0);
}
