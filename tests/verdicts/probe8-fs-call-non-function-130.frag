// Calling a float variable as a function (GLSL §5.7 "Function Calls")
// mesa: reject: 0:5(48): error: no function with name 'x'
#version 130
uniform float u;
void main() { float x = u; gl_FragColor = vec4(x(0.5)); }
