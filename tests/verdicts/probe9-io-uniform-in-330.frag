// `uniform in` in the fragment shader (two storage qualifiers; error).
// mesa: reject: 0:4(1): error: duplicate storage qualifier
#version 330
uniform in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
