// A fragment output at location 8 (≥ gl_MaxDrawBuffers = 8; link error).
// mesa: reject: error: invalid explicit location 8 specified for `a'
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
