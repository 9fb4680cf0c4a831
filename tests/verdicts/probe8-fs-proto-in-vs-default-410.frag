// A prototype with `in` and a definition with no qualifier: `in` is the default, so they match (GLSL §6.1.1)
// mesa: accept
#version 410
out vec4 c;
float f(in float x);
float f(float x) { return x * 0.5; }
void main() { c = vec4(f(1.0)); }
