// A `float[4]` argument to a `float a[3]` parameter: the array sizes must match (GLSL §6.1)
// mesa: reject: 0:6(35): error: no matching function for call to `sum(float[4])'; candidates are:
#version 120
uniform float u[4];
float sum(float a[3]) { return a[0] + a[1] + a[2]; }
void main() { gl_FragColor = vec4(sum(u)); }
