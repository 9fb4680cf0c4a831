// A uniform passed to an `inout` parameter: uniforms are read-only, not l-values (GLSL §4.3.5 "Uniform", §6.1.1)
// mesa: reject: 0:6(17): error: function parameter 'inout x' references the read-only variable 'u'
#version 110
uniform float u;
void f(inout float x) { x *= 0.5; }
void main() { f(u); gl_FragColor = vec4(u); }
