// A for-init that declares an int and a float: one declaration has one type (GLSL §6.3 "Iteration": for-init-statement is one declaration)
// mesa: reject: 0:6(18): error: syntax error, unexpected BASIC_TYPE_TOK, expecting IDENTIFIER or TYPE_IDENTIFIER or NEW_IDENTIFIER
#version 110
void main() {
    float s = 0.0;
    for (int i = 0, float f = 0.5; i < 2; i++) { s += f; }
    gl_FragColor = vec4(s);
}
