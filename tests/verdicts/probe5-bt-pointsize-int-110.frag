// `gl_PointSize = 2;`: int-to-float is implicit from 1.20 (§4.1.10). GLSL 1.10 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(2): error: value of type int cannot be assigned to variable of type float
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
