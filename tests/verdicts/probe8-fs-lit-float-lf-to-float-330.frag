// A `0.5lf` literal assigned to a float in 3.30: no doubles before 4.00 (GLSL 4.00 §4.1.4)
// mesa: reject: 0:5(25): error: syntax error, unexpected ERROR_TOK
#version 330
out vec4 c;
void main() { float k = 0.5lf; c = vec4(k); }
