// A `bool` member of an interface block is an error (no bool varyings). GLSL 1.50 §4.3.4
// mesa: accept
#version 150
in V { flat bool b; } vin;
out vec4 color;
void main() { color = vec4(vin.b ? 1.0 : 0.0); }
