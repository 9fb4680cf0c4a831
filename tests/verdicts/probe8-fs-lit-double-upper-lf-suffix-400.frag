// The double suffix `0.5LF` (GLSL 4.00 §4.1.4 "Floats")
// mesa: accept
#version 400
out vec4 c;
void main() { double k = 0.5LF; c = vec4(float(k)); }
