// Same name and location in both stages (GLSL 4.10 §4.4.1).
// mesa: accept
#version 410
layout(location = 1) in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
