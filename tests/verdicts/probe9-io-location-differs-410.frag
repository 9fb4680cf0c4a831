// Same name, different locations in the two stages (GLSL 4.10).
// mesa: accept
#version 410
layout(location = 1) in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
