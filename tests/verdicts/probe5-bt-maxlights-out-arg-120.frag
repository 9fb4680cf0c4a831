// gl_MaxLights is a constant: passing it to an `out int` parameter is an error. GLSL 1.20 §7.4 "Built-In Constants"
// mesa: reject: 0:6(4): error: function parameter 'out x' is not an lvalue
#version 120
void g(out int x) { x = 1; }
void main() {
    g(gl_MaxLights);
    gl_FragColor = vec4(1.0);
}
