// gl_TexCoord redeclared with 3 elements: .length() is 3, used in int arithmetic. GLSL 1.20 §7.6 "Varying Variables"
// mesa: accept
#version 120
varying vec4 gl_TexCoord[3];
void main() {
    gl_Position = vec4(0.0);
    int n = gl_TexCoord.length() - 1;
    gl_TexCoord[0] = vec4(float(n));
}
