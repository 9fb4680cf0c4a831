// `invariant` on both sides (GLSL §4.6.1).
// mesa: accept
#version 150
invariant out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
