// Case labels that are constant expressions `case N + 1:` with `const int N` (GLSL §6.2 "Selection": case labels are constant integral expressions)
// mesa: accept
#version 130
uniform int u;
const int N = 2;
void main() {
    float s = 0.0;
    switch (u) { case N: s = 0.25; break; case N + 1: s = 0.5; break; case -N: s = 0.75; break; }
    gl_FragColor = vec4(s);
}
