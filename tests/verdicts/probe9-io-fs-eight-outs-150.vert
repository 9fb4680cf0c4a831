// Eight fragment outputs without locations (exactly gl_MaxDrawBuffers; allowed).
// mesa: accept
#version 150
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
