// A dmat4 input takes eight locations (two per column): location 8 is the next free one.
// mesa: accept
#version 410
layout(location = 0) in dmat4 m;
layout(location = 8) in vec4 p;
void main() { gl_Position = vec4(m * dvec4(p)); }
