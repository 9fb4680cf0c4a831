// Two varyings matched by location with swapped names (GLSL 4.10 §4.4.1).
// mesa: accept
#version 410
layout(location = 0) in vec4 b;
layout(location = 1) in vec4 a;
out vec4 fragColor;
void main() {
    fragColor = a - b;
}
