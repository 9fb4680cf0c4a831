// A declaration in an `if` condition: only while and for conditions may declare (GLSL §6.2 "Selection": the condition is a bool expression)
// mesa: reject: 0:7(11): error: syntax error, unexpected NEW_IDENTIFIER, expecting '('
#version 110
uniform float u;
void main() {
    float s = 0.0;
    if (bool b = u > 0.5) s = 1.0;
    gl_FragColor = vec4(s);
}
