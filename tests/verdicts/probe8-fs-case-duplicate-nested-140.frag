// The same case value in an outer and an inner switch: each switch has its own labels (GLSL 1.40 §6.2 "Selection")
// mesa: accept
#version 140
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) {
    case 1:
        switch (u + 1) { case 1: s = 0.5; break; default: s = 0.75; break; }
        break;
    default: s = 0.25; break;
    }
    c = vec4(s);
}
