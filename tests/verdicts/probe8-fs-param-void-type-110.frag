// A parameter of type `void` with a name (GLSL §4.1.1 "Void": void declares an empty parameter list only)
// mesa: reject: 0:4(9): error: named parameter cannot have type `void'
#version 110
float f(void x) { return 0.5; }
void main() { gl_FragColor = vec4(0.5); }
