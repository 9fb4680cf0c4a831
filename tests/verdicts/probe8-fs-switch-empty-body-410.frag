// A switch with an empty body `switch (u) {}` (GLSL §6.2 "Selection")
// mesa: accept
#version 410
out vec4 c;
uniform int u;
void main() {
    float s = 0.5;
    switch (u) { }
    c = vec4(s);
}
