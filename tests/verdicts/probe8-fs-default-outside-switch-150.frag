// A `default:` label outside a switch (GLSL 1.50 §6.2 "Selection")
// mesa: reject: 0:8(16): error: syntax error, unexpected DEFAULT
#version 150
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    if (u == 0) { default: s = 0.5; }
    c = vec4(s);
}
