// gl_VertexID is read-only: assigning to it is an error. GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:5(2): error: assignment to read-only variable 'gl_VertexID'
#version 330
out vec4 c;
void main() {
    c = vec4(1.0);
}
