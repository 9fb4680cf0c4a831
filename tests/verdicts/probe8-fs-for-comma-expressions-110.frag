// Comma expressions in a for loop's init and step `for (i = 0, j = 0; ...; i++, j++)` (GLSL §5.9 sequence operator)
// mesa: accept
#version 110
void main() {
    float s = 0.0;
    int i; int j;
    for (i = 0, j = 2; i < j; i++, j--) { s += 0.25; }
    gl_FragColor = vec4(s);
}
