out vec4 c;
#version 330 core
// expect-error: 2:1 must occur before
void main() { c = vec4(1.0); }
