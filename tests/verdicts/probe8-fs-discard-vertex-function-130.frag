// `discard` inside a function of a vertex shader: only allowed in fragment shaders (GLSL §6.4 "Jumps")
// mesa: reject: 0:5(15): error: `discard' may only appear in a fragment shader
#version 130
void main() { gl_FragColor = vec4(0.5); }
