// A fragment input declared but not read, not declared in the vertex shader (allowed).
// mesa: accept
#version 410
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = vec4(1.0);
}
