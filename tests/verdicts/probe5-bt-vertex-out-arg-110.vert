// gl_Vertex is a read-only attribute: passing it to an `out vec4` parameter is an error. GLSL 1.10 §7.3 "Vertex Shader Built-In Attributes"
// mesa: reject: 0:6(4): error: function parameter 'out p' references the read-only variable 'gl_Vertex'
#version 110
void g(out vec4 p) { p = vec4(1.0); }
void main() {
    g(gl_Vertex);
    gl_Position = vec4(0.0);
}
