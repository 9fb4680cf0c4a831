// A location on the vertex output only, the fragment input matched by name. GLSL 4.10 §4.3.8.1
// mesa: accept
#version 410
layout(location = 3) out vec4 v;
void main() { v = vec4(1.0); gl_Position = vec4(0.0); }
