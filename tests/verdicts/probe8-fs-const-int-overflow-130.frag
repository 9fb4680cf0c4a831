// `const int k = 2147483647 + 1;`: signed overflow in a constant expression wraps (GLSL 1.30 §4.1.3 "Integers": 32-bit wrap-around)
// mesa: accept
#version 130
const int k = 2147483647 + 1;
void main() { gl_FragColor = vec4(k < 0 ? 0.5 : 0.25); }
