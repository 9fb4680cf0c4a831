// gl_FragColor passed to an `out vec4` parameter. GLSL 1.10 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 110
void g(out vec4 p) { p = vec4(0.5); }
void main() {
    g(gl_FragColor);
}
