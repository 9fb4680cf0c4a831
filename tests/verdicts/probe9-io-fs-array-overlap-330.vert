// Output array at location 0 (0..1) overlapping an output at location 1 (link error).
// mesa: reject: error: overlapping component is assigned to fragment shader outputs o and b (component=0)
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
