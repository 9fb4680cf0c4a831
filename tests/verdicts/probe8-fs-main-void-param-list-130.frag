// `void main(void)`: an explicit empty parameter list (GLSL 1.30 §6.1)
// mesa: accept
#version 130
void main(void) { gl_FragColor = vec4(0.5); }
