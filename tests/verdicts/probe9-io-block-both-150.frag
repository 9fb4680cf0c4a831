// Matching output/input blocks (GLSL 1.50 §4.3.7).
// mesa: accept
#version 150
in Data { vec4 v; } e;
out vec4 fragColor;
void main() {
    fragColor = e.v;
}
