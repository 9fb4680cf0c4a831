// gl_FrontColor passed to an `out vec4` parameter. GLSL 1.10 §7.6 "Varying Variables"
// mesa: accept
#version 110
void g(out vec4 p) { p = vec4(0.25); }
void main() {
    gl_Position = vec4(0.0);
    g(gl_FrontColor);
}
