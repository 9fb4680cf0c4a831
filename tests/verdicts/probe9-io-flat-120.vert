// `flat varying` in GLSL 1.20 (flat is a 1.30 keyword; error).
// mesa: reject: 0:4(1): error: syntax error, unexpected NEW_IDENTIFIER
#version 120
flat varying vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
