// A fragment output at location 7 (last draw buffer; allowed).
// mesa: accept
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
