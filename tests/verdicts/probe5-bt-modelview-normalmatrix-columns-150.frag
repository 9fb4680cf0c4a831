// gl_ModelViewMatrix and gl_NormalMatrix are compatibility-profile state: not in the core profile. GLSL 1.50 §7.5 "Built-In Uniform State"
// mesa: reject: 0:6(11): error: `gl_ModelViewMatrix' undeclared
#version 150
out vec4 c;
void main() {
    vec4 v = gl_ModelViewMatrix[1] + vec4(gl_NormalMatrix[0], 1.0);
    c = v;
}
