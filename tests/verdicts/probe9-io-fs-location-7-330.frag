// A fragment output at location 7 (last draw buffer; allowed).
// mesa: accept
#version 330
layout(location = 7) out vec4 a;
void main() {
    a = vec4(1.0);
}
