// Nine fragment outputs at locations 0..8 (more than gl_MaxDrawBuffers = 8; link error).
// mesa: reject: error: invalid explicit location 8 specified for `o8'
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
