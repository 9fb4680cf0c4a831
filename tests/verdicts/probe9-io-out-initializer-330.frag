// An out variable with an initializer (GLSL §4.3.4? error).
// mesa: reject: 0:4(14): error: cannot initialize vertex shader output v
#version 330
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
