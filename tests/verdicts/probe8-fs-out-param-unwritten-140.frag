// An `out` parameter the function never writes: allowed, the value is undefined (GLSL 1.40 §6.1.1)
// mesa: accept
#version 140
out vec4 c;
uniform float u;
float f(out float x) { return u; }
void main() { float a; c = vec4(f(a)); }
