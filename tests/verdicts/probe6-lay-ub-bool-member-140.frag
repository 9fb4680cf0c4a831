// A uniform block holding a `bool`. GLSL 1.40 §4.3.5
// mesa: accept
#version 140
uniform B { bool f; vec4 a; };
out vec4 color;
void main() { color = f ? a : vec4(0.0); }
