// The uint literal 4294967295u, the largest uint (GLSL §4.1.3 "Integers")
// mesa: accept
#version 130
void main() { uint k = 4294967295u; gl_FragColor = vec4(k == 0xFFFFFFFFu ? 0.5 : 0.25); }
