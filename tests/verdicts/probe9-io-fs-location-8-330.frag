// A fragment output at location 8 (≥ gl_MaxDrawBuffers = 8; link error).
// mesa: reject: error: invalid explicit location 8 specified for `a'
#version 330
layout(location = 8) out vec4 a;
void main() {
    a = vec4(1.0);
}
