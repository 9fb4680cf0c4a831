// gl_Color * gl_SecondaryColor: vec4 arithmetic. GLSL 1.10 §7.6 "Varying Variables"
// mesa: accept
#version 110
void main() {
    gl_FragColor = gl_Color * gl_SecondaryColor;
}
