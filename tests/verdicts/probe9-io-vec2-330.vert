// A vec2 varying written by the vertex shader and read by the fragment shader (GLSL §4.3 storage qualifiers).
// mesa: accept
#version 330
out vec2 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec2(1.0);
}
