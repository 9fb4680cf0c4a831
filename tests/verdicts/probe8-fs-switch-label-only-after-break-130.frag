// A switch whose last case label precedes only the closing `}` after a default with a break (GLSL 1.30 §6.2 "Selection")
// mesa: reject: 0:7(48): error: syntax error, unexpected '}'
#version 130
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { default: s = 0.5; break; case 3: }
    gl_FragColor = vec4(s);
}
