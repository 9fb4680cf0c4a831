// noperspective on both sides (GLSL §4.3.9).
// mesa: accept
#version 410
noperspective in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
