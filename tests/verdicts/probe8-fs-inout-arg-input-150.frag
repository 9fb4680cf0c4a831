// A fragment `in` variable passed to an `inout` parameter: inputs are read-only (GLSL §4.3.4 "Inputs", §6.1.1)
// mesa: reject: 0:7(17): error: function parameter 'inout x' references the read-only variable 'v'
#version 150
in vec4 v;
out vec4 c;
void f(inout vec4 x) { x *= 0.5; }
void main() { f(v); c = v; }
