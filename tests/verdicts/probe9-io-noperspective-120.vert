// `noperspective varying` in GLSL 1.20 (1.30 keyword; error).
// mesa: reject: 0:4(1): error: syntax error, unexpected NEW_IDENTIFIER
#version 120
noperspective varying vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
