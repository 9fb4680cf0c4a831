// `discard` in a vertex shader: only allowed in fragment shaders (GLSL §6.4 "Jumps")
// mesa: reject: 0:5(28): error: `discard' may only appear in a fragment shader
#version 330
out vec4 c;
void main() { c = vec4(0.5); }
