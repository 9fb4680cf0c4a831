// Two vertex outputs at the same location (GLSL 4.10 §4.4.2: error).
// mesa: reject: error: vertex shader has multiple outputs explicitly assigned to location 0 and component 0
#version 410
layout(location = 0) in vec4 a;
out vec4 fragColor;
void main() {
    fragColor = a;
}
