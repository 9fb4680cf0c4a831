// An instance name equal to the block name (`uniform B { ... } B;`). GLSL 1.50 §4.3.7
// mesa: reject: 0:6(23): error: `B' undeclared
#version 150
uniform B { vec4 a; } B;
out vec4 color;
void main() { color = B.a; }
