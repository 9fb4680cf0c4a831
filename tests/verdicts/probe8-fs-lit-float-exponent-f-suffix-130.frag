// `5e-1f`: an exponent float with the f suffix (GLSL 1.30 §4.1.4 "Floats")
// mesa: accept
#version 130
void main() { float k = 5e-1f; gl_FragColor = vec4(k); }
