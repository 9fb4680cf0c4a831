// An `out` qualifier on a return type (GLSL 1.50 §6.1)
// mesa: reject: 0:5(11): error: function `f' return type has qualifiers
#version 150
out vec4 c;
out float f(float x) { return x; }
void main() { c = vec4(f(0.5)); }
