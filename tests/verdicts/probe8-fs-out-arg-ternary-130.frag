// A `?:` expression passed to an `out` parameter: the ternary operator does not yield an l-value (GLSL 1.30 §5.8, §6.1.1)
// mesa: accept
#version 130
uniform bool b;
void f(out float x) { x = 1.0; }
void main() { float p = 0.0; float q = 0.0; f(b ? p : q); gl_FragColor = vec4(p, q, 0.0, 1.0); }
