// Varyings matched by layout(location) with different names (GLSL 4.10 §4.4.1/§4.3.4: matching by location).
// mesa: accept
#version 410
layout(location = 0) in vec4 b;
out vec4 fragColor;
void main() {
    fragColor = b;
}
