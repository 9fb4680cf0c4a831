// gl_VertexID is read-only: assigning to it is an error. GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:5(2): error: assignment to read-only variable 'gl_VertexID'
#version 330
void main() {
    gl_VertexID = 1;
    gl_Position = vec4(0.0);
}
