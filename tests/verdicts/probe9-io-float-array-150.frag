// An array of float varyings (GLSL §4.3.6: varyings may be arrays).
// mesa: accept
#version 150
in float v[3];
out vec4 fragColor;
void main() {
    fragColor = vec4(v[0], v[1], v[2], 1.0);
}
