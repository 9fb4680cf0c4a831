// A global const initialised from a uniform: the initializer must be a constant expression (GLSL §4.3.2 "Constant Qualifier")
// mesa: reject: 0:5(17): error: initializer of const variable `k' must be a constant expression
#version 110
uniform float u;
const float k = u;
void main() { gl_FragColor = vec4(k); }
