// Float literal forms `.5`, `1.`, `1e-1`, `2.5E+0` (GLSL §4.1.4 "Floats")
// mesa: accept
#version 330
out vec4 c;
void main() { float k = .5 + 1. * 1e-1 + 2.5E+0 * 0.0; c = vec4(k); }
