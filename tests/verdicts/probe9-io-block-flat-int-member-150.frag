// A flat int member in a block (GLSL 1.50 §4.3.7).
// mesa: accept
#version 150
in Data { flat int i; vec4 v; } d;
out vec4 fragColor;
void main() {
    fragColor = d.v * float(d.i);
}
