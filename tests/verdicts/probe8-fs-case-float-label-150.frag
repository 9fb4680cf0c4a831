// A float case label `case 1.0:` in a switch on an int (GLSL 1.50 §6.2 "Selection")
// mesa: reject: 0:8(20): error: type mismatch with switch init-expression and case label (float != int)
#version 150
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { case 1.0: s = 0.5; break; default: s = 0.25; break; }
    c = vec4(s);
}
