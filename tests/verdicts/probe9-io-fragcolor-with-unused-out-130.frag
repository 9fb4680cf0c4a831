// gl_FragColor written while a user `out vec4` is declared but not written (Mesa?).
// mesa: accept
#version 130
out vec4 o;
void main() {
    gl_FragColor = vec4(1.0);
}
