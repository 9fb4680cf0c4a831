// `discard` in a vertex shader: only allowed in fragment shaders (GLSL §6.4 "Jumps")
// mesa: reject: 0:5(28): error: `discard' may only appear in a fragment shader
#version 330
uniform float u;
void main() { if (u > 0.5) discard; gl_Position = vec4(u); }
