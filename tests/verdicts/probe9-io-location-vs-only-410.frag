// layout(location) in the VS only, matched by name in the FS (GLSL 4.10).
// mesa: accept
#version 410
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
