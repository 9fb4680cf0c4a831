// `sample in` in GLSL 3.30 (sample is a 4.00 keyword; error).
// mesa: reject: 0:4(1): error: syntax error, unexpected NEW_IDENTIFIER
#version 330
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
