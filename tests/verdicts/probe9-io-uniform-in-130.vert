// `uniform in` in the fragment shader (two storage qualifiers; error).
// mesa: reject: 0:4(1): error: duplicate storage qualifier
#version 130
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
