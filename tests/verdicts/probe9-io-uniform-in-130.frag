// `uniform in` in the fragment shader (two storage qualifiers; error).
// mesa: reject: 0:4(1): error: duplicate storage qualifier
#version 130
uniform in vec4 v;
void main() {
    gl_FragColor = v;
}
