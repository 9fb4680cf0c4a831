// An empty uniform block: the grammar needs at least one member. GLSL 1.40 §4.3.5
// mesa: reject: 0:4(13): error: syntax error, unexpected '}'
#version 140
uniform B { };
out vec4 color;
void main() { color = vec4(1.0); }
