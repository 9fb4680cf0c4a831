// A fragment `varying` passed to an `out` parameter: varyings are read-only in a fragment shader (GLSL 1.20 §4.3.6 "Varying", §6.1.1)
// mesa: reject: 0:6(17): error: function parameter 'out x' references the read-only variable 'v'
#version 120
varying vec4 v;
void f(out vec4 x) { x = vec4(0.5); }
void main() { f(v); gl_FragColor = v; }
