// gl_TexCoord redeclared with a size, then indexed by a loop index. GLSL 1.10 §7.6 "Varying Variables"
// mesa: accept
#version 110
varying vec4 gl_TexCoord[2];
void main() {
    gl_Position = vec4(0.0);
    for (int i = 0; i < 2; i++) gl_TexCoord[i] = vec4(float(i));
}
