// gl_TexCoord[0] written from gl_MultiTexCoord0.st; the fragment shader reads gl_TexCoord[0]. GLSL 1.10 §7.6 "Varying Variables"
// mesa: accept
#version 110
void main() {
    gl_FragColor = gl_TexCoord[0];
}
