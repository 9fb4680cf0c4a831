// A `uniform` storage qualifier on a parameter: only const, in, out, inout are allowed (GLSL §6.1.1)
// mesa: reject: 0:5(9): error: syntax error, unexpected UNIFORM
#version 330
out vec4 c;
float f(uniform float x) { return x; }
void main() { c = vec4(f(0.5)); }
