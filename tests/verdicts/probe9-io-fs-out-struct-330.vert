// A struct fragment output (error).
// mesa: reject: 0:5(1): error: fragment shader output cannot have struct or matrix type
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
