// gl_FrontFacing is a bool: no implicit bool-to-float conversion. GLSL 1.20 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:5(2): error: initializer of type bool cannot be assigned to variable of type float
#version 120
void main() {
    float f = gl_FrontFacing;
    gl_FragColor = vec4(f);
}
