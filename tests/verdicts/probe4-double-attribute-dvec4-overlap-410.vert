// A dvec4 input takes two locations: another input at the second one overlaps it.
// mesa: accept
#version 410
layout(location = 0) in dvec4 d;
layout(location = 1) in vec4 p;
void main() { gl_Position = vec4(d) + p; }
