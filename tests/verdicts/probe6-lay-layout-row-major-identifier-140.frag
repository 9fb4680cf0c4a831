// `row_major` as a variable name in 1.40: GLSL 1.40 §3.6 does not list it as a keyword (it is a layout qualifier identifier, §4.3.5.1)
// mesa: reject: 0:5(21): error: syntax error, unexpected ROW_MAJOR, expecting ',' or ';'
#version 140
out vec4 color;
void main() { float row_major = 1.0; color = vec4(row_major); }
