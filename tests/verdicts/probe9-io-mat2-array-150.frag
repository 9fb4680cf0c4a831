// An array of mat2 varyings (GLSL §4.3.6).
// mesa: accept
#version 150
in mat2 v[2];
out vec4 fragColor;
void main() {
    fragColor = vec4(v[0][0], v[1][1]);
}
