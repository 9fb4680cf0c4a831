// An expression `a + b` passed to an `out` parameter: not an l-value (GLSL §6.1.1)
// mesa: reject: 0:6(43): error: function parameter 'out x' is not an lvalue
#version 120
uniform float u;
void f(out float x) { x = 1.0; }
void main() { float a = u; float b = u; f(a + b); gl_FragColor = vec4(a); }
