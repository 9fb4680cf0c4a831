// gl_TexCoord[0] written from gl_MultiTexCoord0.st; the fragment shader reads gl_TexCoord[0]. GLSL 1.10 §7.6 "Varying Variables"
// mesa: accept
#version 110
void main() {
    gl_Position = ftransform();
    gl_TexCoord[0] = vec4(gl_MultiTexCoord0.st, 0.0, 1.0);
}
