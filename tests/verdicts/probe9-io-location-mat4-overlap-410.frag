// A mat4 output at location 0 (uses 0..3) and a vec4 at location 2 (overlap; error).
// mesa: reject: error: vertex shader has multiple outputs explicitly assigned to location 2 and component 0
#version 410
layout(location = 0) in mat4 m;
layout(location = 2) in vec4 b;
out vec4 fragColor;
void main() {
    fragColor = m[0] + b;
}
