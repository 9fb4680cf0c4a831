// gl_Position passed to an `out vec4` parameter (an l-value output). GLSL 1.10 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
