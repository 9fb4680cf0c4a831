// A switch on a bool: the init-expression must be a scalar integer (GLSL §6.2 "Selection")
// mesa: reject: 0:8(10): error: switch-statement expression must be scalar integer
#version 330
out vec4 c;
uniform bool u;
void main() {
    float s = 0.0;
    switch (u) { case 1: s = 0.5; break; default: s = 0.25; break; }
    c = vec4(s);
}
