// gl_PointSize written from float(gl_VertexID). GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    gl_FragColor = vec4(1.0);
}
