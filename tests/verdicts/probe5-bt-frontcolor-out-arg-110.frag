// gl_FrontColor passed to an `out vec4` parameter. GLSL 1.10 §7.6 "Varying Variables"
// mesa: accept
#version 110
void main() {
    gl_FragColor = gl_Color;
}
