// `09`: an octal literal with the digit 9 (GLSL §4.1.3 "Integers": octal digits are 0-7)
// mesa: reject: 0:4(24): error: syntax error, unexpected INTCONSTANT, expecting ',' or ';'
#version 110
void main() { int k = 09; gl_FragColor = vec4(float(k) * 0.1); }
