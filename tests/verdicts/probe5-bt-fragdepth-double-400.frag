// `gl_FragDepth = double(0.5);`: no implicit double-to-float conversion. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: reject: 0:6(2): error: value of type double cannot be assigned to variable of type float
#version 400
out vec4 c;
void main() {
    gl_FragDepth = double(0.5);
    c = vec4(1.0);
}
