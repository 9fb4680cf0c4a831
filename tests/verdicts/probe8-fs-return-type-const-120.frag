// A `const` qualifier on a return type (GLSL §6.1: return types take no qualifiers)
// mesa: reject: 0:4(13): error: function `f' return type has qualifiers
#version 120
const float f(float x) { return x; }
void main() { gl_FragColor = vec4(f(0.5)); }
