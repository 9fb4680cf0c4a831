// gl_TexCoord redeclared with 2 elements in the fragment shader: .length() is 2. GLSL 1.20 §7.6 "Varying Variables"
// mesa: accept
#version 120
varying vec4 gl_TexCoord[2];
void main() {
    int n = gl_TexCoord.length();
    gl_FragColor = gl_TexCoord[n - 1];
}
