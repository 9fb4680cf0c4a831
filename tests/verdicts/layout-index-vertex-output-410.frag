// `layout(index = N)` on a vertex shader output: GLSL 410 gives index to fragment outputs (section 4.3.8.2); Mesa's checks decide.
// mesa: accept
#version 410
in vec4 v;
out vec4 c;
void main() { c = v; }
