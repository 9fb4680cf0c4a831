// A switch on an ivec2: the init-expression must be a scalar integer (GLSL 1.50 §6.2 "Selection")
// mesa: reject: 0:8(10): error: switch-statement expression must be scalar integer
#version 150
out vec4 c;
uniform ivec2 u;
void main() {
    float s = 0.0;
    switch (u) { case 1: s = 0.5; break; default: s = 0.25; break; }
    c = vec4(s);
}
