// `discard` in a helper function called from a fragment shader's main (GLSL §6.4 "Jumps")
// mesa: accept
#version 400
out vec4 c;
uniform float u;
void kill(float x) { if (x > 0.5) discard; }
void main() { kill(u); c = vec4(u); }
