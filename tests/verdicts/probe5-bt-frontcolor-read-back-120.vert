// gl_FrontColor read back after being written (outputs are readable). GLSL 1.20 §7.6 "Varying Variables"
// mesa: accept
#version 120
void main() {
    gl_Position = vec4(0.0);
    gl_FrontColor = vec4(0.5);
    gl_FrontColor = gl_FrontColor * 2.0;
    gl_BackColor = gl_FrontColor.gbra;
}
