// A struct fragment output (GLSL 1.50 §4.3.4: fragment outputs cannot be structures; error).
// mesa: reject: 0:5(1): error: fragment shader output cannot have struct or matrix type
#version 150
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
