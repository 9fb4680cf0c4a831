// A non-square mat2x3 varying (GLSL 1.20 §4.3.6 adds non-square matrix varyings).
// mesa: accept
#version 330
in mat2x3 v;
out vec4 fragColor;
void main() {
    fragColor = vec4(v[0], 1.0);
}
