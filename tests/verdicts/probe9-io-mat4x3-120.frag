// A non-square mat4x3 varying (GLSL 1.20 §4.3.6 adds non-square matrix varyings).
// mesa: accept
#version 120
varying mat4x3 v;
void main() {
    gl_FragColor = vec4(v[3], 1.0);
}
