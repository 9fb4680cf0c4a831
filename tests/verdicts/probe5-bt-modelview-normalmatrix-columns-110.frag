// gl_ModelViewMatrix[1] + vec4(gl_NormalMatrix[0], 1.0): matrix columns are vectors. GLSL 1.10 §7.5 "Built-In Uniform State"
// mesa: accept
#version 110
void main() {
    vec4 v = gl_ModelViewMatrix[1] + vec4(gl_NormalMatrix[0], 1.0);
    gl_FragColor = v;
}
