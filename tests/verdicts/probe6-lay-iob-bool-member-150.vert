// A `bool` member of an interface block is an error (no bool varyings). GLSL 1.50 §4.3.4
// mesa: accept
#version 150
out V { flat bool b; } vout;
void main() { vout.b = true; gl_Position = vec4(0.0); }
