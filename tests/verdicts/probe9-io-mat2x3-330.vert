// A non-square mat2x3 varying (GLSL 1.20 §4.3.6 adds non-square matrix varyings).
// mesa: accept
#version 330
out mat2x3 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = mat2x3(1.0);
}
