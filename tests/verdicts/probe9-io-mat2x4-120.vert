// A non-square mat2x4 varying (GLSL 1.20 §4.3.6 adds non-square matrix varyings).
// mesa: accept
#version 120
varying mat2x4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = mat2x4(1.0);
}
