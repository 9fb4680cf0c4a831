// gl_FrontColor read back after being written (outputs are readable). GLSL 1.20 §7.6 "Varying Variables"
// mesa: accept
#version 120
void main() {
    gl_FragColor = gl_Color;
}
