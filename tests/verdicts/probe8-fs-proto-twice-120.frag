// The same prototype declared twice before its definition: redeclaring a prototype is allowed (GLSL §6.1)
// mesa: accept
#version 120
float f(float x);
float f(float y);
float f(float z) { return z * 0.5; }
void main() { gl_FragColor = vec4(f(1.0)); }
