// A switch on an int with a uint case label `case 1u:`: types must match (GLSL 1.40 §6.2 "Selection")
// mesa: reject: 0:8(20): error: type mismatch with switch init-expression and case label (uint != int)
#version 140
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { case 1u: s = 0.5; break; default: s = 0.25; break; }
    c = vec4(s);
}
