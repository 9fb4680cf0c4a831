// A switch on a uint with uint case labels `case 1u:` (GLSL 3.30 §6.2 "Selection")
// mesa: accept
#version 330
out vec4 c;
uniform uint u;
void main() {
    float s = 0.0;
    switch (u) { case 1u: s = 0.5; break; default: s = 0.25; break; }
    c = vec4(s);
}
