// flat on both sides for a vec4 (GLSL §4.3.9).
// mesa: accept
#version 410
flat in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
