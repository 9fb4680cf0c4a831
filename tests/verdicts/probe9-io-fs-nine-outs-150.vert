// Nine fragment outputs without locations (more than gl_MaxDrawBuffers = 8; link error).
// mesa: reject: error: too many fragment shader outputs (max 8)
#version 150
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
