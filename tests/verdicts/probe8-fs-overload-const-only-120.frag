// Two definitions that differ only in a `const` parameter qualifier: an error, the signature is the same (GLSL §6.1)
// mesa: reject: 0:5(7): error: function `f' parameter `x' qualifiers don't match prototype
#version 120
float f(const float x) { return x; }
float f(float x) { return x * 2.0; }
void main() { gl_FragColor = vec4(f(0.5)); }
