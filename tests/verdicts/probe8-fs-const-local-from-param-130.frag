// A local const initialised from a function parameter: not a constant expression (GLSL §4.3.2, §4.3.3; GLSL 4.20 relaxes this)
// mesa: reject: 0:5(36): error: initializer of const variable `k' must be a constant expression
#version 130
uniform float u;
float f(float x) { const float k = x * 2.0; return k; }
void main() { gl_FragColor = vec4(f(u)); }
