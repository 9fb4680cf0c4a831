// The double suffix `0.5lf`: double-precision floats come with GLSL 4.00 (§4.1.4 "Floats")
// mesa: reject: 0:5(26): error: syntax error, unexpected ERROR_TOK
#version 150
out vec4 c;
void main() { double k = 0.5lf; c = vec4(float(k)); }
