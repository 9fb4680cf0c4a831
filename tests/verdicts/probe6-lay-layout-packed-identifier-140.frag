// `packed` is a reserved keyword (GLSL 1.40 §3.6): a variable cannot be named so
// mesa: reject: 0:5(21): error: syntax error, unexpected PACKED_TOK, expecting ',' or ';'
#version 140
out vec4 color;
void main() { float packed = 1.0; color = vec4(packed); }
