// `layout(location = 7) out vec4 o[2];` spills past the draw buffers (link error).
// mesa: reject: error: insufficient contiguous locations available for fragment shader output `o' -256 3 7
#version 330
layout(location = 7) out vec4 o[2];
void main() {
    o[0] = vec4(1.0);
    o[1] = vec4(0.5);
}
