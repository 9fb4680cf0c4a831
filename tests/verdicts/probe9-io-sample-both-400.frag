// `sample` on both sides (GLSL 4.00 §4.3.9).
// mesa: accept
#version 400
sample in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
