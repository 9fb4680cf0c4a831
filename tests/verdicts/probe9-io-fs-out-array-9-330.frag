// Fragment output array of 9 (> gl_MaxDrawBuffers; link error).
// mesa: reject: error: insufficient contiguous locations available for fragment shader output `o'
#version 330
out vec4 o[9];
void main() {
    for (int i = 0; i < 9; i++) o[i] = vec4(1.0);
}
