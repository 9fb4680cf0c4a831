// `uint u = gl_PrimitiveID;`: the implicit int-to-uint conversion is GLSL 4.00's. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:6(2): error: initializer of type int cannot be assigned to variable of type uint
#version 330
out vec4 c;
void main() {
    uint u = gl_PrimitiveID;
    c = vec4(float(u));
}
