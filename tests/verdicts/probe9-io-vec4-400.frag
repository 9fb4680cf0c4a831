// A vec4 varying written by the vertex shader and read by the fragment shader (GLSL §4.3 storage qualifiers).
// mesa: accept
#version 400
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
