// gl_VertexID is read-only: passing it to an `out int` parameter is an error. GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(4): error: function parameter 'out x' references the read-only variable 'gl_VertexID'
#version 330
out vec4 c;
void main() {
    c = vec4(1.0);
}
