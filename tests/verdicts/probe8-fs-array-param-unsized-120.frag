// An unsized array parameter `float a[]`: function parameters must be explicitly sized (GLSL §6.1.1)
// mesa: reject: 0:5(9): error: arrays passed as parameters must have a declared size
#version 120
uniform float u[3];
float f(float a[]) { return a[0]; }
void main() { gl_FragColor = vec4(f(u)); }
