// Assigning to a const after its declaration: constants are read-only (GLSL §4.3.2 "Constant Qualifier")
// mesa: reject: 0:5(15): error: assignment to read-only variable 'k'
#version 130
const float k = 0.5;
void main() { k = 0.25; gl_FragColor = vec4(k); }
