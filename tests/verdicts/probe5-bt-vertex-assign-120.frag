// gl_Vertex is a read-only attribute: assigning to it is an error. GLSL 1.20 §7.3 "Vertex Shader Built-In Attributes"
// mesa: reject: 0:5(2): error: assignment to read-only variable 'gl_Vertex'
#version 120
void main() {
    gl_FragColor = vec4(1.0);
}
