// A hex float with a fraction `0x1.8p0`: not a GLSL literal (GLSL 1.30 §4.1.4 "Floats")
// mesa: reject: 0:4(28): error: syntax error, unexpected FLOATCONSTANT, expecting ',' or ';'
#version 130
void main() { float k = 0x1.8p0; gl_FragColor = vec4(k * 0.25); }
