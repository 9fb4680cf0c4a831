// gl_ClipDistance redeclared with 2 elements, written from float(gl_VertexID). GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
out float gl_ClipDistance[2];
void main() {
    gl_Position = vec4(0.0);
    gl_ClipDistance[0] = 0.0;
    gl_ClipDistance[1] = float(gl_VertexID);
}
