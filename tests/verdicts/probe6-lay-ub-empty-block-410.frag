// An empty uniform block with an instance name. GLSL 4.10 §4.3.7
// mesa: reject: 0:4(13): error: syntax error, unexpected '}'
#version 410
uniform B { } b;
out vec4 color;
void main() { color = vec4(1.0); }
