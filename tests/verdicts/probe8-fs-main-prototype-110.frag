// A prototype of main before its definition: allowed (GLSL §6.1)
// mesa: accept
#version 110
void main();
void main() { gl_FragColor = vec4(0.5); }
