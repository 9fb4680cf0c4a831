// A user `float dot(vec3, vec3)`: redefining a built-in (allowed in 1.10 and 1.20, not from 1.30: GLSL 1.30 §6.1)
// mesa: accept
#version 130
float dot(vec3 a, vec3 b) { return a.x * b.x; }
void main() { gl_FragColor = vec4(dot(vec3(0.5), vec3(1.0))); }
