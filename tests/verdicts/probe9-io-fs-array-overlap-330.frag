// Output array at location 0 (0..1) overlapping an output at location 1 (link error).
// mesa: reject: error: overlapping component is assigned to fragment shader outputs o and b (component=0)
#version 330
layout(location = 0) out vec4 o[2];
layout(location = 1) out vec4 b;
void main() {
    o[0] = vec4(1.0);
    o[1] = vec4(0.5);
    b = vec4(0.25);
}
