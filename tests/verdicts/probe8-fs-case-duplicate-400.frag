// Two `case 1:` labels in one switch: case label values must be unique (GLSL 1.30 §6.2 "Selection")
// mesa: reject: 0:8(44): error: duplicate case value
#version 400
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { case 1: s = 0.5; break; case 1: s = 0.25; break; }
    c = vec4(s);
}
