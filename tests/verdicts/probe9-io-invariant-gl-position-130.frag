// `invariant gl_Position;` in the vertex shader (GLSL §4.6.1).
// mesa: accept
#version 130
in vec4 v;
void main() {
    gl_FragColor = v;
}
