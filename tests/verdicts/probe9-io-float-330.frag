// A float varying written by the vertex shader and read by the fragment shader (GLSL §4.3 storage qualifiers).
// mesa: accept
#version 330
in float v;
out vec4 fragColor;
void main() {
    fragColor = vec4(v);
}
