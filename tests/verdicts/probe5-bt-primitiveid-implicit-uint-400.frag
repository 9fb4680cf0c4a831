// `uint u = gl_PrimitiveID;`: the implicit int-to-uint conversion is GLSL 4.00's. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    uint u = gl_PrimitiveID;
    c = vec4(float(u));
}
