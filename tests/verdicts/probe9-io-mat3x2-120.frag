// A non-square mat3x2 varying (GLSL 1.20 §4.3.6 adds non-square matrix varyings).
// mesa: accept
#version 120
varying mat3x2 v;
void main() {
    gl_FragColor = vec4(v[0], v[1]);
}
