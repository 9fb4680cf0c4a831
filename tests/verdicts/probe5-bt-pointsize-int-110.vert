// `gl_PointSize = 2;`: int-to-float is implicit from 1.20 (§4.1.10). GLSL 1.10 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(2): error: value of type int cannot be assigned to variable of type float
#version 110
void main() {
    gl_Position = vec4(0.0);
    gl_PointSize = 2;
}
