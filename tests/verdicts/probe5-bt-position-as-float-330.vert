// gl_Position is a vec4: assigning it to a float is an error. GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(2): error: initializer of type vec4 cannot be assigned to variable of type float
#version 330
void main() {
    gl_Position = vec4(0.0);
    float f = gl_Position;
    gl_Position.x = f;
}
