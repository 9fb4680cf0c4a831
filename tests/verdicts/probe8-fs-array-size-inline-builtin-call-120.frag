// `float a[int(max(2.0, 3.0))]`: an array size that calls built-ins directly (GLSL §4.3.3 "Constant Expressions")
// mesa: accept
#version 120
uniform float u[int(max(2.0, 3.0))];
void main() { gl_FragColor = vec4(u[2]); }
