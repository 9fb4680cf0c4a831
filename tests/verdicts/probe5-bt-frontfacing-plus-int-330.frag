// gl_FrontFacing is a bool: `gl_FrontFacing + 1` is an error. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:6(10): error: operands to arithmetic operators must be numeric
#version 330
out vec4 c;
void main() {
    int i = gl_FrontFacing + 1;
    c = vec4(float(i));
}
