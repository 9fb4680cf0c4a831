// `const float k = f(0.5);` with a user function: user function calls are not constant expressions (GLSL §4.3.3)
// mesa: reject: 0:5(17): error: initializer of const variable `k' must be a constant expression
#version 120
float f(float x) { return x * 0.5; }
const float k = f(0.5);
void main() { gl_FragColor = vec4(k); }
