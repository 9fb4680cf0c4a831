// gl_Position is a vec4: assigning it to a float is an error. GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(2): error: initializer of type vec4 cannot be assigned to variable of type float
#version 330
out vec4 c;
void main() {
    c = vec4(1.0);
}
