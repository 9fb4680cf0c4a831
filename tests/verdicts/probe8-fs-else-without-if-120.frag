// `else` without a preceding `if` (GLSL §6.2 "Selection")
// mesa: reject: 0:4(30): error: syntax error, unexpected ELSE
#version 120
void main() { float s = 0.5; else s = 0.25; gl_FragColor = vec4(s); }
