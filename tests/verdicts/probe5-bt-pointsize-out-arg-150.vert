// gl_PointSize passed to an `out float` parameter. GLSL 1.50 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 150
void g(out float x) { x = 3.0; }
void main() {
    gl_Position = vec4(0.0);
    g(gl_PointSize);
}
