// A flat int member in a block (GLSL 1.50 §4.3.7).
// mesa: accept
#version 150
out Data { flat int i; vec4 v; } d;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    d.i = 1; d.v = vec4(1.0);
}
