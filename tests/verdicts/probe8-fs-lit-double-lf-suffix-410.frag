// The double suffix `0.5lf`: double-precision floats come with GLSL 4.00 (§4.1.4 "Floats")
// mesa: accept
#version 410
out vec4 c;
void main() { double k = 0.5lf; c = vec4(float(k)); }
