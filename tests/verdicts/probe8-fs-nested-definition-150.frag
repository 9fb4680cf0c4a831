// A function defined inside main: function definitions must be at global scope (GLSL §6.1)
// mesa: reject: 0:6(19): error: syntax error, unexpected '{', expecting ';'
#version 150
out vec4 c;
void main() {
    float f(float x) { return x; }
    c = vec4(f(0.5));
}
