// `layout(location = 7) out vec4 o[2];` spills past the draw buffers (link error).
// mesa: reject: error: insufficient contiguous locations available for fragment shader output `o' -256 3 7
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
