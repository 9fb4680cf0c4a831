// `gl_PrimitiveID + 1u`: int plus uint is an error before 4.00. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:6(11): error: could not implicitly convert operands to arithmetic operator
#version 330
out vec4 c;
void main() {
    uint u = gl_PrimitiveID + 1u;
    c = vec4(float(u));
}
