// Two vertex outputs at the same location (GLSL 4.10 §4.4.2: error).
// mesa: reject: error: vertex shader has multiple outputs explicitly assigned to location 0 and component 0
#version 410
layout(location = 0) out vec4 a;
layout(location = 0) out vec4 b;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    a = vec4(1.0); b = vec4(0.5);
}
