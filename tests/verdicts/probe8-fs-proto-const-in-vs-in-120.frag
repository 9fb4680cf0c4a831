// A prototype with a `const in` parameter and a definition with plain `in`: the qualifiers differ (GLSL §6.1.1)
// mesa: reject: 0:5(7): error: function `f' parameter `x' qualifiers don't match prototype
#version 120
float f(const in float x);
float f(in float x) { return x + 0.25; }
void main() { gl_FragColor = vec4(f(0.25)); }
