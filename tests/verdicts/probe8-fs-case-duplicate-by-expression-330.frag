// `case 2:` and `case 1 + 1:` in one switch: the values collide after constant folding (GLSL 3.30 §6.2 "Selection")
// mesa: reject: 0:8(44): error: duplicate case value
#version 330
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { case 2: s = 0.5; break; case 1 + 1: s = 0.25; break; }
    c = vec4(s);
}
