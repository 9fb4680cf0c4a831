// A prototype with a `const` parameter and a definition without: Mesa requires the parameter qualifiers to match (GLSL §6.1.1)
// mesa: reject: 0:6(7): error: function `f' parameter `x' qualifiers don't match prototype
#version 150
out vec4 c;
float f(const float x);
float f(float x) { return x * 2.0; }
void main() { c = vec4(f(0.25)); }
