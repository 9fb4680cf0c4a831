// An input block with no output block of its block name (members equal) is a link error. GLSL 1.50 §4.3.7
// mesa: reject: error: Input block `W' is not an output of the previous stage
#version 150
out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
