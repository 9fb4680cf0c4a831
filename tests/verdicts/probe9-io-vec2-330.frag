// A vec2 varying written by the vertex shader and read by the fragment shader (GLSL §4.3 storage qualifiers).
// mesa: accept
#version 330
in vec2 v;
out vec4 fragColor;
void main() {
    fragColor = vec4(v, 0.0, 1.0);
}
