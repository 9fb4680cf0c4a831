// A non-square mat2x4 varying (GLSL 1.20 §4.3.6 adds non-square matrix varyings).
// mesa: accept
#version 120
varying mat2x4 v;
void main() {
    gl_FragColor = v[1];
}
