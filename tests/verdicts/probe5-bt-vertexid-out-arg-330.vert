// gl_VertexID is read-only: passing it to an `out int` parameter is an error. GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(4): error: function parameter 'out x' references the read-only variable 'gl_VertexID'
#version 330
void g(out int x) { x = 1; }
void main() {
    g(gl_VertexID);
    gl_Position = vec4(0.0);
}
