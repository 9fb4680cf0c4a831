// gl_PointSize written from float(gl_VertexID). GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    gl_Position = vec4(0.0);
    gl_PointSize = float(gl_VertexID) + 1.0;
}
