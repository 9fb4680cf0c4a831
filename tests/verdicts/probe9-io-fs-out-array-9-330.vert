// Fragment output array of 9 (> gl_MaxDrawBuffers; link error).
// mesa: reject: error: insufficient contiguous locations available for fragment shader output `o'
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
