// An output block in 1.40 (in/out blocks are 1.50; error).
// mesa: reject: 0:4(1): error: #version 150 required for using interface blocks
#version 140
in Data { vec4 v; } d;
out vec4 fragColor;
void main() {
    fragColor = d.v;
}
