// A fragment `in` variable passed to an `inout` parameter: inputs are read-only (GLSL §4.3.4 "Inputs", §6.1.1)
// mesa: reject: 0:7(17): error: function parameter 'inout x' references the read-only variable 'v'
#version 150
out vec4 v;
void main() { v = vec4(0.5); gl_Position = vec4(0.0); }
