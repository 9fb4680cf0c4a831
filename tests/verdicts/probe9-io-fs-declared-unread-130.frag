// A fragment input declared but not read, not declared in the vertex shader (allowed).
// mesa: accept
#version 130
in vec4 v;
void main() {
    gl_FragColor = vec4(1.0);
}
