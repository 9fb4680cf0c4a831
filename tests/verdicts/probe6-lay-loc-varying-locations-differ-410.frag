// The same varying name with location 0 in one stage and 1 in the other: the input has no matching output. GLSL 4.10 §4.3.8.1
// mesa: accept
#version 410
layout(location = 1) in vec4 v;
out vec4 color;
void main() { color = v; }
