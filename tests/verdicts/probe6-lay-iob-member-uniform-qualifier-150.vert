// A `uniform` qualifier on a member of an output block is an error. GLSL 1.50 §4.3.7
// mesa: reject: 0:4(1): error: uniform/in/out qualifier on interface block member does not match the interface block
#version 150
out V { uniform vec4 a; } vout;
void main() { gl_Position = vout.a; }
