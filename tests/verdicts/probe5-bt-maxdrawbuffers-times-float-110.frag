// `gl_MaxDrawBuffers * 0.5`: an int constant times a float needs 1.20's implicit conversion. GLSL 1.10 §7.4 "Built-In Constants"
// mesa: reject: 0:5(12): error: could not implicitly convert operands to arithmetic operator
#version 110
void main() {
    float f = gl_MaxDrawBuffers * 0.5;
    gl_FragColor = vec4(f);
}
