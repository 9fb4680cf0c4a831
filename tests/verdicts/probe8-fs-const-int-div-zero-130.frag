// `const int k = 1 / 0;`: integer division by zero in a constant expression (GLSL §5.9: the result is undefined)
// mesa: accept
#version 130
const int k = 1 / 0;
void main() { gl_FragColor = vec4(float(k)); }
