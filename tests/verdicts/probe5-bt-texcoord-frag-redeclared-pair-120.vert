// gl_TexCoord redeclared with 2 elements in the fragment shader; the vertex shader writes gl_TexCoord[0] and [1] without redeclaring it. GLSL 1.20 §7.6 "Varying Variables"
// mesa: accept
#version 120
void main() {
    gl_Position = vec4(0.0);
    gl_TexCoord[0] = vec4(0.5);
    gl_TexCoord[1] = vec4(0.25);
}
