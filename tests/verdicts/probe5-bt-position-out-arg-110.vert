// gl_Position passed to an `out vec4` parameter (an l-value output). GLSL 1.10 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 110
void g(out vec4 p) { p = vec4(1.0); }
void main() {
    g(gl_Position);
}
