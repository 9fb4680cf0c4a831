// `sample in` in GLSL 3.30 (sample is a 4.00 keyword; error).
// mesa: reject: 0:4(1): error: syntax error, unexpected NEW_IDENTIFIER
#version 330
sample in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
