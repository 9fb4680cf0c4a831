// Calling a function after a local variable of its name hid it: the call names a variable (GLSL §4.2 "Scoping")
// mesa: reject: 0:5(50): error: no function with name 'f'
#version 120
float f(float x) { return x; }
void main() { float f = 0.5; gl_FragColor = vec4(f(f)); }
