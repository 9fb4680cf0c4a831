// A parameter with a default value `float x = 1.0`: GLSL has no default arguments (grammar: parameter_declarator)
// mesa: reject: 0:4(17): error: syntax error, unexpected '=', expecting ')'
#version 120
float f(float x = 1.0) { return x; }
void main() { gl_FragColor = vec4(f(0.5)); }
