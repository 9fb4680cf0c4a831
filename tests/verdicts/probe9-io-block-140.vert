// An output block in 1.40 (in/out blocks are 1.50; error).
// mesa: reject: 0:4(1): error: #version 150 required for using interface blocks
#version 140
out Data { vec4 v; } d;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    d.v = vec4(1.0);
}
