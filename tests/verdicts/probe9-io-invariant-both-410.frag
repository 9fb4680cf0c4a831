// `invariant` on both sides (GLSL §4.6.1).
// mesa: accept
#version 410
invariant in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
