// An interface block member with an initializer is an error. GLSL 1.50 §4.3.7
// mesa: reject: 0:4(16): error: syntax error, unexpected '=', expecting ',' or ';'
#version 150

out vec4 color;
void main() { color = vec4(1.0); }
