// `gl_FragCoord`, a read-only input, passed to an `inout` parameter (GLSL §7.2 "Fragment Shader Special Variables", §6.1.1)
// mesa: reject: 0:5(17): error: function parameter 'inout x' references the read-only variable 'gl_FragCoord'
#version 130
void f(inout vec4 x) { x *= 0.5; }
void main() { f(gl_FragCoord); gl_FragColor = gl_FragCoord; }
