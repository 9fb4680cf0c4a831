// `invariant v;` after v is used (GLSL §4.6.1: must precede use; error).
// mesa: reject: 0:6(1): error: variable `v' may not be redeclared `invariant' after being used
#version 130
in vec4 v;
void main() {
    gl_FragColor = v;
}
