// gl_MaxClipDistances is GLSL 1.30's: not declared in 1.20. GLSL 1.20 §7.4 "Built-In Constants"
// mesa: reject: 0:5(10): error: `gl_MaxClipDistances' undeclared
#version 120
void main() {
    int n = gl_MaxClipDistances;
    gl_FragColor = vec4(float(n));
}
