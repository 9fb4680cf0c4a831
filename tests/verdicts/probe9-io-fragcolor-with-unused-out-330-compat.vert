// gl_FragColor written while a user `out vec4` is declared but not written (Mesa?).
// mesa: accept
#version 330 compatibility
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
