// Assigning to a `const in` parameter inside the function: it is read-only (GLSL §6.1.1)
// mesa: reject: 0:4(29): error: assignment to read-only variable 'x'
#version 120
float f(const in float x) { x = 1.0; return x; }
void main() { gl_FragColor = vec4(f(0.5)); }
