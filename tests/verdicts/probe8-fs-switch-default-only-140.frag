// A switch with only a default label (GLSL 1.40 §6.2 "Selection")
// mesa: accept
#version 140
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { default: s = 0.5; }
    c = vec4(s);
}
