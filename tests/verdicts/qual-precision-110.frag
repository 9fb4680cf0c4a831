// Precision qualifiers arrive in GLSL 1.30. GLSL 1.30 §4.5 "Precision and Precision Qualifiers"
// mesa: reject: 0:4(15): error: syntax error, unexpected BASIC_TYPE_TOK, expecting '{'
#version 110
uniform highp vec4 u;
void main() {
    gl_FragColor = u;
}
