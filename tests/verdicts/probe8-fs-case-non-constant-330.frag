// A case label that names a uniform: case labels must be constant expressions (GLSL §6.2 "Selection")
// mesa: reject: 0:9(20): error: switch statement case label must be a constant expression
#version 330
out vec4 c;
uniform int u;
uniform int k;
void main() {
    float s = 0.0;
    switch (u) { case k: s = 0.5; break; default: s = 0.25; break; }
    c = vec4(s);
}
