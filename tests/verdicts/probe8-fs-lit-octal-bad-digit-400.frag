// `09`: an octal literal with the digit 9 (GLSL §4.1.3 "Integers": octal digits are 0-7)
// mesa: reject: 0:5(24): error: syntax error, unexpected INTCONSTANT, expecting ',' or ';'
#version 400
out vec4 c;
void main() { int k = 09; c = vec4(float(k) * 0.1); }
