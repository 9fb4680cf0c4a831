// A fragment input declared but not read, not declared in the vertex shader (allowed).
// mesa: accept
#version 130
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
