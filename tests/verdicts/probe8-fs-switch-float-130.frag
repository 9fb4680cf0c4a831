// A switch on a float: the init-expression must be a scalar integer (GLSL 1.30 §6.2 "Selection")
// mesa: reject: 0:7(10): error: switch-statement expression must be scalar integer
#version 130
uniform float u;
void main() {
    float s = 0.0;
    switch (u) { case 1: s = 0.5; break; default: s = 0.25; break; }
    gl_FragColor = vec4(s);
}
