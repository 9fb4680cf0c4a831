// A float varying written by the vertex shader and read by the fragment shader (GLSL §4.3 storage qualifiers).
// mesa: accept
#version 330
out float v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = 1.0;
}
