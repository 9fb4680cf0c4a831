// An array element passed to an `out` parameter: an l-value (GLSL §6.1.1)
// mesa: accept
#version 120
uniform float u;
void f(out float x) { x = u; }
void main() { float a[2]; a[1] = 0.0; f(a[1]); gl_FragColor = vec4(a[1]); }
