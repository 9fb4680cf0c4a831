// Two functions that differ only in return type: an error (GLSL §6.1: overloads must differ in parameter types)
// mesa: reject: 0:5(6): error: function `f' return type doesn't match prototype
#version 110
float f(float x) { return x; }
vec2 f(float x) { return vec2(x); }
void main() { gl_FragColor = vec4(f(0.5)); }
