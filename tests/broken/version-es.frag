#version 300 es
// expect-error: 1:10 GLSL ES
precision mediump float;
out vec4 c;
void main() { c = vec4(1.0); }
