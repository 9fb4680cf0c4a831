// A mat4 output at location 0 (uses 0..3) and a vec4 at location 2 (overlap; error).
// mesa: reject: error: vertex shader has multiple outputs explicitly assigned to location 2 and component 0
#version 410
layout(location = 0) out mat4 m;
layout(location = 2) out vec4 b;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    m = mat4(1.0); b = vec4(0.5);
}
