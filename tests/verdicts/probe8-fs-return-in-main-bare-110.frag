// A bare `return;` in main exits main (GLSL §6.4 "Jumps")
// mesa: accept
#version 110
uniform float u;
void main() { gl_FragColor = vec4(u); if (u > 0.5) return; gl_FragColor = vec4(0.25); }
