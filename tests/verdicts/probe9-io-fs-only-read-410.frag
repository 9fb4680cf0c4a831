// An input read by the fragment shader that the vertex shader does not declare (link: 1.10/1.20 error; Mesa 1.30+?).
// mesa: accept
#version 410
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
