// A user `float sin(float)` after 1.30: GLSL 1.30 and later say built-in functions cannot be redefined (GLSL 1.30 §6.1 "Function Definitions")
// mesa: accept
#version 410
out vec4 c;
float sin(float x) { return x * 0.5; }
void main() { c = vec4(sin(1.0)); }
