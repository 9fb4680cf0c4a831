// a redeclared gl_ClipDistance[2] indexed by gl_VertexID % 2. GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 330
out float gl_ClipDistance[2];
void main() {
    gl_Position = vec4(0.0);
    gl_ClipDistance[gl_VertexID % 2] = 1.0;
}
