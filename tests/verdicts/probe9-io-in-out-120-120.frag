// `out`/`in` globals in GLSL 1.20 (storage qualifiers in/out added in 1.30; error).
// mesa: reject: 0:4(1): error: `out' qualifier in declaration of `v' only valid for function parameters in GLSL 1.20
#version 120
in vec4 v;
void main() {
    gl_FragColor = v;
}
