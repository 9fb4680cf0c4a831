// A declaration without initializer in a `while` condition: the condition declaration must be initialized (GLSL 1.30 grammar: condition)
// mesa: reject: 0:6(15): error: syntax error, unexpected ')', expecting '='
#version 130
void main() {
    float s = 0.0;
    while (bool b) { s += 0.25; break; }
    gl_FragColor = vec4(s);
}
