// an out sampler parameter. GLSL 4.00 §4.1.7
// mesa: reject: 0:6(12): error: out and inout parameters cannot contain opaque variables
#version 400
uniform samplerCubeArray r;
out vec4 c;
void f(out samplerCubeArray t) { }
void main() { samplerCubeArray x; f(x); c = vec4(0.0); }
