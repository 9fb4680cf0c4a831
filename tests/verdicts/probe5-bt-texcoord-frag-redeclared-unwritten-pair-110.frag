// gl_TexCoord redeclared in the fragment shader, not written by the vertex shader: a built-in varying, not a user one. GLSL 1.10 §7.6 "Varying Variables"
// mesa: accept
#version 110
varying vec4 gl_TexCoord[2];
void main() {
    gl_FragColor = gl_TexCoord[1];
}
