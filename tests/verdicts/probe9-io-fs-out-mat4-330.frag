// A mat4 fragment output (GLSL §4.3.4: fragment outputs cannot be matrices; error).
// mesa: reject: 0:4(1): error: fragment shader output cannot have struct or matrix type
#version 330
out mat4 o;
void main() {
    o = mat4(1.0);
}
