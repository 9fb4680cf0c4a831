// A mat4 fragment output (GLSL §4.3.4: fragment outputs cannot be matrices; error).
// mesa: reject: 0:4(1): error: fragment shader output cannot have struct or matrix type
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
