// `const int k = 1 << 32;`: shifting by the bit width gives an undefined value (GLSL §5.9 "Expressions")
// mesa: accept
#version 130
const int k = 1 << 32;
void main() { gl_FragColor = vec4(float(k) * 0.5); }
