// The same varying name with location 0 in one stage and 1 in the other: the input has no matching output. GLSL 4.10 §4.3.8.1
// mesa: accept
#version 410
layout(location = 0) out vec4 v;
void main() { v = vec4(1.0); gl_Position = vec4(0.0); }
