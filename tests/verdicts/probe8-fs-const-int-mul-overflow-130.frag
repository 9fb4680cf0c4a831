// `const int k = 65536 * 65536;`: multiplication overflow in a constant expression (GLSL 1.30 §4.1.3)
// mesa: accept
#version 130
const int k = 65536 * 65536;
void main() { gl_FragColor = vec4(k == 0 ? 0.5 : 0.25); }
