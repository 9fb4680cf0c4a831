// A const initialised from a swizzle of a const vector (GLSL 1.10 §4.3.3 "Constant Expressions")
// mesa: accept
#version 110
const vec3 a = vec3(0.25, 0.5, 0.75);
const vec2 b = a.zx;
void main() { gl_FragColor = vec4(b, 0.0, 1.0); }
