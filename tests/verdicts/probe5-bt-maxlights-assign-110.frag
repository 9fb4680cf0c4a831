// gl_MaxLights is a constant: assigning to it is an error. GLSL 1.10 §7.4 "Built-In Constants"
// mesa: reject: 0:5(2): error: assignment to read-only variable 'gl_MaxLights'
#version 110
void main() {
    gl_MaxLights = 3;
    gl_FragColor = vec4(1.0);
}
