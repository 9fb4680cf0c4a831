// The hex uint literal `0XFFu` with an uppercase X (GLSL 1.30 §4.1.3 "Integers")
// mesa: accept
#version 130
void main() { uint k = 0XFFu; gl_FragColor = vec4(float(k) / 255.0); }
