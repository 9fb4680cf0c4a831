// `layout(index = N)` on a vertex shader output: GLSL 330 gives index to fragment outputs (section 4.3.8.2); Mesa's checks decide.
// mesa: reject: 0:4(1): error: explicit index requires explicit location
#version 330
layout(index = 1) out vec4 v;
void main() { v = vec4(1.0); gl_Position = vec4(0.0); }
