// A user `float sin(float)` in 1.20: "A shader can redefine built-in functions" (GLSL 1.20 §6.1 "Function Definitions")
// mesa: accept
#version 120
float sin(float x) { return x * 0.5; }
void main() { gl_FragColor = vec4(sin(1.0)); }
