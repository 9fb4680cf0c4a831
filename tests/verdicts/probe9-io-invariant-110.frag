// `invariant varying` in GLSL 1.10 (invariant is 1.20+; error).
// mesa: reject: 0:4(1): error: syntax error, unexpected NEW_IDENTIFIER
#version 110
varying vec4 v;
void main() {
    gl_FragColor = v;
}
