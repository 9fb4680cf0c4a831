// gl_ClipDistance read in the fragment shader without a redeclaration (sized by its constant index); the vertex shader writes it. GLSL 1.50 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 150
void main() {
    gl_Position = vec4(0.0);
    gl_ClipDistance[0] = 0.5;
}
