// `const out` (GLSL §4.3: only one storage qualifier; error).
// mesa: reject: 0:4(1): error: duplicate storage qualifier
#version 130
in vec4 v;
void main() {
    gl_FragColor = v;
}
