// `default:` as the last label with no statement after it (GLSL 3.30 §6.2 "Selection")
// mesa: reject: 0:8(48): error: syntax error, unexpected '}'
#version 330
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { case 0: s = 0.5; break; default: }
    c = vec4(s);
}
