// An out variable with an initializer (GLSL §4.3.4? error).
// mesa: reject: 0:4(14): error: cannot initialize vertex shader output v
#version 330
out vec4 v = vec4(1.0);
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
