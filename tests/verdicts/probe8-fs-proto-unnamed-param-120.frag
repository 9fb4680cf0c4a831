// A prototype with an unnamed parameter, defined later with a named one (GLSL §6.1: parameter names are optional in prototypes)
// mesa: accept
#version 120
float f(float);
void main() { gl_FragColor = vec4(f(1.0)); }
float f(float x) { return x * 0.5; }
