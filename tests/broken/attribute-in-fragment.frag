#version 110
// `attribute` belongs to the vertex shader (GLSL 1.10 section 4.3.3): refused at the
// declaration, in GLSL's words.
// expect-error: 5:1 `attribute` variables may only be declared in the vertex shader
attribute vec4 colour;
void main() { gl_FragColor = colour; }
