// The suffix `0.5Lf`: mixed case is not a floating-suffix (GLSL 4.00 §4.1.4: lf or LF)
// mesa: reject: 0:5(29): error: syntax error, unexpected NEW_IDENTIFIER, expecting ',' or ';'
#version 400
out vec4 c;
void main() { double k = 0.5Lf; c = vec4(float(k)); }
