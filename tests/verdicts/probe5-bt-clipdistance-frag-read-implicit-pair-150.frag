// gl_ClipDistance read in the fragment shader without a redeclaration (sized by its constant index); the vertex shader writes it. GLSL 1.50 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 150
out vec4 c;
void main() {
    float d = gl_ClipDistance[0] + 1.0;
    c = vec4(d);
}
