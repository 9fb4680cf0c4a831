// `layout(index = N)` on a vertex shader output: GLSL 410 gives index to fragment outputs (section 4.3.8.2); Mesa's checks decide.
// mesa: accept
#version 410
layout(location = 0, index = 1) out vec4 v;
void main() { v = vec4(1.0); gl_Position = vec4(0.0); }
