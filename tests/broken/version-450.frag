#version 450 core
// expect-error: 1:10 not supported
out vec4 c;
void main() { c = vec4(1.0); }
