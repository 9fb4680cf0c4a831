// gl_VertexID is an int: `gl_VertexID * 2 - 1` is int arithmetic. GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    gl_FragColor = vec4(1.0);
}
