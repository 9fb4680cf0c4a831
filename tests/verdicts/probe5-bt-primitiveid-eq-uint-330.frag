// `gl_PrimitiveID == 0u`: int vs uint, allowed only with 4.00's implicit conversions. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:6(11): error: operands of `==' must have the same type
#version 330
out vec4 c;
void main() {
    bool b = gl_PrimitiveID == 0u;
    c = vec4(float(b));
}
