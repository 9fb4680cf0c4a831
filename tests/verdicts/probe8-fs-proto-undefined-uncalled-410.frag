// A prototype with no definition that nothing calls: allowed (GLSL §6.1 "Function Definitions")
// mesa: accept
#version 410
out vec4 c;
float f(float x);
void main() { c = vec4(0.5); }
