// A parameter that has the function's own name: the parameter hides the function inside the body (GLSL §4.2 "Scoping")
// mesa: accept
#version 110
float f(float f) { return f * 0.5; }
void main() { gl_FragColor = vec4(f(1.0)); }
