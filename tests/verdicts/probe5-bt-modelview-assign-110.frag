// gl_ModelViewMatrix is a uniform: assigning to it is an error. GLSL 1.10 §7.5 "Built-In Uniform State"
// mesa: reject: 0:5(2): error: assignment to read-only variable 'gl_ModelViewMatrix'
#version 110
void main() {
    gl_ModelViewMatrix = mat4(1.0);
    gl_FragColor = gl_ModelViewMatrix[0];
}
