// A call to a function that is declared only after the call: an error (GLSL §6.1: functions must be declared before use)
// mesa: reject: 0:4(35): error: no function with name 'f'
#version 110
void main() { gl_FragColor = vec4(f(0.5)); }
float f(float x) { return x; }
