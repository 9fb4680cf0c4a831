// gl_TexCoord redeclared in the fragment shader, not written by the vertex shader: a built-in varying, not a user one. GLSL 1.10 §7.6 "Varying Variables"
// mesa: accept
#version 110
void main() {
    gl_Position = vec4(0.0);
}
