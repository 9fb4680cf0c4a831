// gl_TexCoord redeclared with 3 elements: .length() is 3, used in int arithmetic. GLSL 1.20 §7.6 "Varying Variables"
// mesa: accept
#version 120
void main() {
    gl_FragColor = vec4(1.0);
}
