// `gl_PrimitiveID == 0u`: int vs uint, allowed only with 4.00's implicit conversions. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    bool b = gl_PrimitiveID == 0u;
    c = vec4(float(b));
}
