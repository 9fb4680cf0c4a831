// `const int k = 5 % 0;`: modulus by zero in a constant expression (GLSL 1.30 §5.9)
// mesa: accept
#version 130
const int k = 5 % 0;
void main() { gl_FragColor = vec4(float(k)); }
