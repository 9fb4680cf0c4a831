// gl_TexCoord[0] + gl_TexCoord[1]: constant indices into the unsized built-in. GLSL 1.10 §7.6 "Varying Variables"
// mesa: accept
#version 110
void main() {
    gl_FragColor = gl_TexCoord[0] + gl_TexCoord[1];
}
