// The float suffix `0.5f` (GLSL 1.20 §4.1.4 "Floats" adds floating-suffix f F)
// mesa: accept
#version 130
void main() { float k = 0.5f; gl_FragColor = vec4(k); }
