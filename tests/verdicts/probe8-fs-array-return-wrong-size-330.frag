// A `float[3]` function that returns a `float[2]`: the returned type must match (GLSL §6.1)
// mesa: reject: 0:6(16): error: `return' with wrong type float[2], in function `f' returning float[3]
#version 330
out vec4 c;
uniform float u;
float[3] f() { return float[2](u, u); }
void main() { float a[3] = f(); c = vec4(a[1]); }
