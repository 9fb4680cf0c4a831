// A bool fragment output (error).
// mesa: reject: 0:4(1): error: fragment shader output cannot have type bool
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
