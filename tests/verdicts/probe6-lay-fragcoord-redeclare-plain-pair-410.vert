// A gl_FragCoord redeclaration with no layout qualifier linked with a vertex shader. GLSL 4.10 §4.3.8.1
// mesa: accept
#version 410
void main() { gl_Position = vec4(0.0); }
