// A uniform block member with an initializer is an error. GLSL 1.40 §4.3.5
// mesa: reject: 0:4(21): error: syntax error, unexpected '=', expecting ',' or ';'
#version 140
uniform B { float f = 1.0; };
out vec4 color;
void main() { color = vec4(f); }
